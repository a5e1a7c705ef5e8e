#include "analysis/controllability.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace omnigen {

namespace {
// Relative tolerance for "zero" in rank and parallelism decisions: specs give geometry to a few digits, so
// anything below 1e-9 of the scale is an exact degeneracy written with rounding.
constexpr double kTol = 1e-9;

Eigen::Vector3d column(const WheelGeometry& w) { return {w.ax, w.ay, w.x * w.ay - w.y * w.ax}; }
}  // namespace

ControllabilityReport analyse_controllability(const std::vector<WheelGeometry>& wheels) {
  ControllabilityReport r;
  const int n = static_cast<int>(wheels.size());
  if (n == 0) return r;
  Eigen::MatrixXd G(3, n);
  double scale = 1.0;
  for (int i = 0; i < n; ++i) {
    G.col(i) = column(wheels[i]);
    scale = std::max(scale, std::hypot(wheels[i].x, wheels[i].y));
  }
  static_assert(kTol == rank_threshold, "one rank rule");
  r.G = rank_info(G.transpose(), scale);
  r.rank_G = r.G.rank;

  r.all_rollers_parallel = true;
  for (int i = 1; i < n; ++i) {
    double cross = wheels[0].ax * wheels[i].ay - wheels[0].ay * wheels[i].ax;
    if (std::abs(cross) > kTol) r.all_rollers_parallel = false;
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((column(wheels[i]) - column(wheels[j])).norm() <= kTol * scale ||
          (column(wheels[i]) + column(wheels[j])).norm() <= kTol * scale)
        r.acting_as_one.emplace_back(wheels[i].name, wheels[j].name);
  for (int i = 0; i < n && r.satisfying_triple.empty(); ++i)
    for (int j = i + 1; j < n && r.satisfying_triple.empty(); ++j)
      for (int k = j + 1; k < n && r.satisfying_triple.empty(); ++k) {
        Eigen::Matrix3d M;
        M << column(wheels[i]), column(wheels[j]), column(wheels[k]);
        if (std::abs(M.determinant()) > kTol * scale) r.satisfying_triple = {wheels[i].name, wheels[j].name, wheels[k].name};
      }
  return r;
}

std::string ControllabilityReport::explanation() const {
  if (rank_G >= 3) return {};
  std::string s = "the input matrix G (Borisov Eq. 4.5) has rank " + std::to_string(rank_G) +
                  " < 3: no three wheels satisfy Eq. (4.3), det(alpha_i, alpha_j, alpha_k; (J r, alpha)) != 0";
  if (all_rollers_parallel) s += "; all roller axes are parallel";
  for (const auto& [a, b] : acting_as_one) s += "; wheels " + a + " and " + b + " act as one (alpha_i || alpha_j || r_ij)";
  return s;
}

}  // namespace omnigen
