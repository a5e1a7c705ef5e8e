// Body velocities and accelerations from a log: through the wheel-rate map from the wheel angles or rates, or
// from the pose (omnigen/fit.hpp).
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "internal.hpp"
#include "omnigen/fit.hpp"

namespace omnigen {

Eigen::MatrixXd wheel_rate_map(const AnyModel& m, const std::vector<double>& p) {
  const int npose = m.nx - m.nz;
  std::vector<double> c(static_cast<size_t>(m.nc) + 1), x(static_cast<size_t>(m.nx), 0.0), r(static_cast<size_t>(m.nw));
  m.prepare(p.data(), c.data());
  Eigen::MatrixXd B(m.nw, m.nz);
  for (int a = 0; a < m.nz; ++a) {
    std::fill(x.begin(), x.end(), 0.0);
    x[static_cast<size_t>(npose + a)] = 1;
    m.wheel_rates(x.data(), c.data(), r.data());
    for (int i = 0; i < m.nw; ++i) B(i, a) = r[static_cast<size_t>(i)];
  }
  return B;
}

bool has_all(const FitLog& log, const std::string& prefix, const std::vector<std::string>& wheels) {
  for (const auto& w : wheels)
    if (!log.has(prefix + w)) return false;
  return true;
}

namespace {

// z = B^+ (rates), zdot = B^+ (accelerations), the rates and accelerations smoothed from the wheel angles (or
// rates) of every wheel.
void kinematics_from_wheels(const AnyModel& m, const std::vector<double>& p, const FitLog& log, bool angles, bool remove_spikes,
                            BodyKinematics& k) {
  const size_t n = log.size();
  k.source = angles ? "wheel angles" : "wheel rates";
  const Eigen::MatrixXd B = wheel_rate_map(m, p);
  const Eigen::MatrixXd Bp = (B.transpose() * B).ldlt().solve(B.transpose());  // z = B^+ rates
  std::vector<std::vector<double>> clean;
  std::vector<const std::vector<double>*> signals;
  for (const auto& w : m.wheel_names) signals.push_back(&log.at((angles ? "angle_" : "rate_") + w));
  if (remove_spikes) {
    const int h0 = choose_half_width(log.t, signals);
    for (auto& sp : signals) {
      clean.push_back(*sp);
      k.despiked += despike(log.t, clean.back(), h0);
    }
    for (size_t i = 0; i < signals.size(); ++i) signals[i] = &clean[i];
  }
  const int half = k.half = choose_half_width(log.t, signals);
  for (int i = 0; i < m.nw; ++i) {
    const Smoothed s = smooth_derivatives(log.t, *signals[static_cast<size_t>(i)], half);
    const std::vector<double>& rate = angles ? s.d1 : s.value;
    const std::vector<double>& acc = angles ? s.d2 : s.d1;
    for (size_t j = 0; j < n; ++j)
      for (int a = 0; a < m.nz; ++a) {
        k.z[j][static_cast<size_t>(a)] += Bp(a, i) * rate[j];
        k.zdot[j][static_cast<size_t>(a)] += Bp(a, i) * acc[j];
      }
  }
}

// The pose (x, y, phi) of a vehicle on the plane: v = R(phi)^T pdot, omega = phidot; vdot = R^T pddot - omega J v.
void kinematics_from_pose(const FitLog& log, BodyKinematics& k) {
  const size_t n = log.size();
  k.source = "pose";
  std::vector<double> phi = log.at("phi");
  for (size_t j = 1; j < n; ++j) phi[j] = phi[j - 1] + std::remainder(phi[j] - phi[j - 1], 2 * M_PI);  // unwrap
  const int half = k.half = choose_half_width(log.t, {&log.at("x"), &log.at("y"), &phi});
  const Smoothed X = smooth_derivatives(log.t, log.at("x"), half), Yy = smooth_derivatives(log.t, log.at("y"), half),
                 P = smooth_derivatives(log.t, phi, half);
  for (size_t j = 0; j < n; ++j) {
    const double c = std::cos(P.value[j]), s = std::sin(P.value[j]);
    const double v1 = c * X.d1[j] + s * Yy.d1[j], v2 = -s * X.d1[j] + c * Yy.d1[j], om = P.d1[j];
    k.z[j] = {v1, v2, om};
    k.zdot[j] = {c * X.d2[j] + s * Yy.d2[j] + om * v2, -s * X.d2[j] + c * Yy.d2[j] - om * v1, P.d2[j]};
  }
}

// The states of a vehicle on the plane, by name: the pose (x, y, phi), then the body velocities (v1, v2, omega).
bool plane_layout(const AnyModel& m) {
  static const std::vector<std::string> plane = {"x", "y", "phi", "v1", "v2", "omega"};
  return m.state_names == plane;
}

}  // namespace

BodyKinematics body_kinematics(const AnyModel& m, const std::vector<double>& p, const FitLog& log, bool remove_spikes) {
  BodyKinematics k;
  k.z.assign(log.size(), std::vector<double>(static_cast<size_t>(m.nz), 0.0));
  k.zdot = k.z;
  const bool angles = has_all(log, "angle_", m.wheel_names), rates = has_all(log, "rate_", m.wheel_names);
  if (angles || rates) {
    kinematics_from_wheels(m, p, log, angles, remove_spikes, k);
    return k;
  }
  if (plane_layout(m) && log.has("x") && log.has("y") && log.has("phi")) {
    kinematics_from_pose(log, k);
    return k;
  }
  throw std::invalid_argument("log " + log.file + " has neither all wheel angles (angle_<wheel>), all wheel rates (rate_<wheel>) nor the pose (x, y, phi)");
}

}  // namespace omnigen
