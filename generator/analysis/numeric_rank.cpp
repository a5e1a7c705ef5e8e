#include "analysis/numeric_rank.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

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

std::string certificate_number(double v) {
  if (v == 0) v = 0;  // no "-0"
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

nlohmann::ordered_json rank_json(const RankInfo& r) {
  auto rounded = [](double v) { return std::strtod(certificate_number(v).c_str(), nullptr); };
  return {{"rank", r.rank}, {"sigma_max", rounded(r.sigma_max)}, {"sigma_min", rounded(r.sigma_min)}, {"gap", rounded(r.gap())}};
}

std::string sigma_words(const RankInfo& r) {
  return "sigma_min = " + certificate_number(r.sigma_min) + " = " +
         certificate_number(r.sigma_max > 0 ? r.sigma_min / r.sigma_max : 0) + " sigma_max";
}

}  // namespace omnigen
