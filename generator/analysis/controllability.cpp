#include "analysis/controllability.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "spec/spec.hpp"

namespace omnigen {

namespace {
// Relative tolerance for "zero" in rank and parallelism decisions: specs give geometry to a few digits, so
// anything below 1e-9 of the scale is an exact degeneracy written with rounding.
constexpr double kTol = 1e-9;

Eigen::Vector3d column(const WheelGeometry& w) { return {w.ax, w.ay, w.x * w.ay - w.y * w.ax}; }

// The plane's sentence: the rank of G and the body motions no torque drives (empty when controllable).
std::string plane_shortfall(const Spec& spec) {
  const GiNaC::exmap values = spec.parameter_values();
  std::vector<WheelGeometry> geo;
  for (const auto& w : spec.wheels)  // the reader checked that each is a real number
    geo.push_back({w.name, evaluate(w.x.value, values), evaluate(w.y.value, values), evaluate(w.roller_x, values),
                   evaluate(w.roller_y, values)});
  const ControllabilityReport rep = analyse_controllability(geo);
  return rep.rank_G < 3 ? rep.explanation() : std::string();
}

// The sphere's: the rank of the rho_i = r_i x alpha_i (empty when 3).
std::string sphere_shortfall(const Spec& spec) {
  const SphereSpec& sp = spec.sphere();
  const GiNaC::exmap values = spec.parameter_values();
  Eigen::MatrixXd G(3, static_cast<Eigen::Index>(sp.wheels.size()));
  for (size_t i = 0; i < sp.wheels.size(); ++i) {
    const auto& w = sp.wheels[i];
    const GiNaC::ex r[3] = {w.position[0].value, w.position[1].value, w.position[2].value};
    const GiNaC::ex rho[3] = {r[1] * w.roller[2] - r[2] * w.roller[1], r[2] * w.roller[0] - r[0] * w.roller[2],
                              r[0] * w.roller[1] - r[1] * w.roller[0]};
    for (int k = 0; k < 3; ++k) {
      const double v = evaluate(rho[k], values);  // of numbers the reader checked; the reader's bound on magnitudes
      if (!(std::abs(v) <= 1e300))
        throw UserError(w.pos, "wheels[" + std::to_string(i) + "]", "expected a number of magnitude at most 1e300");
      G(k, static_cast<Eigen::Index>(i)) = v;
    }
  }
  int rank = 0;
  if (G.cols() > 0) {
    const Eigen::VectorXd sv = G.jacobiSvd().singularValues();
    for (int k = 0; k < sv.size(); ++k) rank += sv(k) > kTol * std::max(1e-300, sv(0)) ? 1 : 0;
  }
  if (rank >= 3) return {};
  return "the vectors rho_i = r_i x alpha_i of Borisov Eq. (5.2), through which the axle torques act, span rank " +
         std::to_string(rank) + " < 3 (" + std::to_string(sp.wheels.size()) +
         " wheels; at least 3 with independent rho_i are needed)";
}
}  // namespace

void check_controllable(Spec& spec, bool allow_uncontrollable) {
  const std::string shortfall = spec.on_sphere() ? sphere_shortfall(spec) : plane_shortfall(spec);
  if (shortfall.empty()) return;
  const std::string msg = "layout is not controllable: " + shortfall;
  const SourcePos& where = spec.on_sphere() ? spec.sphere().wheels_pos : spec.wheels_pos;
  if (!allow_uncontrollable) throw UserError(where, "wheels", msg + " (pass --allow-uncontrollable to derive it anyway)");
  spec.controllable = false;
  spec.warnings.push_back(msg + "; its header has no inverse_dynamics");
}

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
  r.size = scale;
  r.G = rank_info(G.transpose(), scale);
  r.rank_G = r.G.rank;
  // G^T z = 0 <=> z is a left singular vector of G of a zero singular value (or beyond G's n columns).
  Eigen::JacobiSVD<Eigen::MatrixXd> full(G, Eigen::ComputeFullU);
  for (int k = r.rank_G; k < 3; ++k) {
    const Eigen::Vector3d z = full.matrixU().col(k);
    r.undrivable.push_back({z(0), z(1), z(2)});
  }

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

std::string describe_body_motion(const std::array<double, 3>& z, double size) {
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", std::abs(v) < 1e-12 ? 0.0 : v);
    return std::string(b);
  };
  const double v = std::hypot(z[0], z[1]);
  // A rotation about a point 1000 layout sizes away is, for the vehicle, a translation.
  if (std::abs(z[2]) * 1000 * size <= v) {
    if (std::abs(z[1]) <= kTol * v) return "translation along body x (forward)";
    if (std::abs(z[0]) <= kTol * v) return "sideways translation along body y";
    return "translation along the body direction (" + num(z[0] / v) + ", " + num(z[1] / v) + ")";
  }
  // A rotation about the body point p: the velocity of O is omega e_z x (O - p) = omega (p_y, -p_x).
  const double px = -z[1] / z[2], py = z[0] / z[2];
  if (std::hypot(px, py) <= kTol * size) return "yaw in place (rotation about O)";
  return "rotation about the body point (" + num(px) + ", " + num(py) + ")";
}

std::string ControllabilityReport::explanation() const {
  if (rank_G >= 3) return {};
  std::string s = "the wheels cannot drive ";
  for (size_t k = 0; k < undrivable.size(); ++k)
    s += (k ? k + 1 == undrivable.size() ? " nor " : ", " : "") + describe_body_motion(undrivable[k], size);
  s += " (no wheel torque acts along it: the null space of G^T); the input matrix G (Borisov Eq. 4.5) has rank " + std::to_string(rank_G) +
                  " < 3: no three wheels satisfy Eq. (4.3), det(alpha_i, alpha_j, alpha_k; (J r, alpha)) != 0";
  if (all_rollers_parallel) s += "; all roller axes are parallel";
  for (const auto& [a, b] : acting_as_one) s += "; wheels " + a + " and " + b + " act as one (alpha_i || alpha_j || r_ij)";
  return s;
}

}  // namespace omnigen
