#include "analysis/numeric_rank.hpp"

#include <algorithm>

namespace omnigen {

RankInfo rank_info(const Eigen::MatrixXd& M, double scale) {
  RankInfo r;
  if (M.size() == 0) return r;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  r.sigma_max = s(0);
  const double cut = rank_threshold * scale * std::max(1.0, s(0));
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > cut) ++r.rank;
  if (r.rank > 0) {
    r.sigma_min = s(r.rank - 1);
    r.weakest = svd.matrixV().col(r.rank - 1);
  }
  if (r.rank < s.size()) r.sigma_next = s(r.rank);
  return r;
}

}  // namespace omnigen
