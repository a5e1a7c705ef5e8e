// Control along a prescribed trajectory (Borisov, Kilin, Mamaev 2015, Sec. 4.2): the pose (x, y, phi)(t) with its
// first two derivatives gives the body velocities and accelerations,
//     v = R(phi)^T (xdot, ydot),  omega = phidot,  vdot = R(phi)^T (xddot, yddot) - omega J v,  omegadot = phiddot,
// and the generated inverse dynamics gives the axle torques (minimum norm for more than three wheels); the
// reactions of Eq. (2.2) follow from the model at those torques.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "omnigen/any_model.hpp"
#include "omnigen/body.hpp"
#include "omnigen/csv.hpp"
#include "omnigen/spline.hpp"

namespace omnigen {

// Pose, velocity and acceleration in the world at time t.
struct PoseSample {
  double p[3], v[3], a[3];
};
using PoseTrajectory = std::function<PoseSample(double t)>;

// s(t) = sin^2(pi t / 2) and its derivatives: the smooth 0 -> 1 ramp of Eq. (4.6)/(4.7).
inline void ramp(double t, double& s, double& sd, double& sdd) {
  const double pi = 3.14159265358979323846;
  s = std::sin(pi * t / 2) * std::sin(pi * t / 2);
  sd = pi / 2 * std::sin(pi * t);
  sdd = pi * pi / 2 * std::cos(pi * t);
}

// Eq. (4.6): x = 0, y = l0 s, phi = psi0 s.
inline PoseTrajectory line_rotate(double l0, double psi0) {
  return [=](double t) {
    double s, sd, sdd;
    ramp(t, s, sd, sdd);
    return PoseSample{{0, l0 * s, psi0 * s}, {0, l0 * sd, psi0 * sd}, {0, l0 * sdd, psi0 * sdd}};
  };
}

// Eq. (4.7): x = l0 s, y = R sin(2 pi s), phi = atan(2 pi R / l0 cos(2 pi s)).
inline PoseTrajectory sine(double R, double l0) {
  return [=](double t) {
    const double pi = 3.14159265358979323846, w = 2 * pi;
    double s, sd, sdd;
    ramp(t, s, sd, sdd);
    const double c = std::cos(w * s), sn = std::sin(w * s), k = w * R / l0;
    // y(s) and phi(s) = atan(g(s)), g = k cos(w s); derivatives in s, then the chain rule in t.
    const double y_s = R * w * c, y_ss = -R * w * w * sn;
    const double g = k * c, g_s = -k * w * sn, g_ss = -k * w * w * c;
    const double phi_s = g_s / (1 + g * g), phi_ss = (g_ss * (1 + g * g) - 2 * g * g_s * g_s) / ((1 + g * g) * (1 + g * g));
    return PoseSample{{l0 * s, R * sn, std::atan(g)},
                      {l0 * sd, y_s * sd, phi_s * sd},
                      {l0 * sdd, y_ss * sd * sd + y_s * sdd, phi_ss * sd * sd + phi_s * sdd}};
  };
}

// The trajectory f run `duration` times as slowly: the same poses, p(t / T), velocities / T, accelerations / T^2.
// Eq. (4.6) and (4.7) take 1 s; a longer duration plans the same path with smaller torques (by 1/T^2 for a
// model without friction: every term of the equations is quadratic in the rates).
inline PoseTrajectory time_scaled(PoseTrajectory f, double duration) {
  return [f = std::move(f), T = duration](double t) {
    PoseSample q = f(t / T);
    for (int i = 0; i < 3; ++i) q.v[i] /= T, q.a[i] /= T * T;
    return q;
  };
}

// Length of the path of the reference point over [0, t_end]: composite Simpson on the speed, 2000 intervals (the
// speed of Eq. 4.6/4.7 is smooth: 1e-12 relative).
inline double path_length(const PoseTrajectory& f, double t_end) {
  const int n = 2000;
  const double h = t_end / n;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const PoseSample q = f(k * h);
    const double speed = std::hypot(q.v[0], q.v[1]);
    sum += speed * (k == 0 || k == n ? 1 : k % 2 ? 4 : 2);
  }
  return sum * h / 3;
}

// Poses from a CSV with columns t, x, y, phi (strictly increasing t, at least 4 rows), through a smoothing spline
// per coordinate (alpha = 0 interpolates); phi is unwrapped first, so a log that wraps at +-pi turns smoothly.
// Time is counted from the first row (a log that starts at t = 1234.5 s plans from t = 0).
inline PoseTrajectory spline_trajectory(const CsvTable& table, double alpha) {
  require_increasing(table, "t", 4);
  std::vector<double> t = table.column("t");
  const double t0 = t.front();
  for (double& v : t) v -= t0;
  std::vector<double> phi = table.column("phi");
  const double pi = 3.14159265358979323846;
  for (std::size_t r = 1; r < phi.size(); ++r) phi[r] -= 2 * pi * std::round((phi[r] - phi[r - 1]) / (2 * pi));
  const std::vector<SmoothingSpline> s = {SmoothingSpline(t, table.column("x"), alpha), SmoothingSpline(t, table.column("y"), alpha),
                                          SmoothingSpline(t, phi, alpha)};
  return [s](double t) {
    PoseSample q;
    for (int i = 0; i < 3; ++i) s[static_cast<size_t>(i)].eval(t, q.p[i], q.v[i], q.a[i]);
    return q;
  };
}

// State (x, y, phi, v1, v2, omega) and body accelerations (v1dot, v2dot, omegadot) of a pose sample.
inline void body_motion(const PoseSample& q, double x[6], double zdot[3]) {
  const double c = std::cos(q.p[2]), s = std::sin(q.p[2]);
  x[0] = q.p[0], x[1] = q.p[1], x[2] = q.p[2];
  x[3] = c * q.v[0] + s * q.v[1];
  x[4] = -s * q.v[0] + c * q.v[1];
  x[5] = q.v[2];
  // vdot = R^T a - omega J v, J v = (-v2, v1).
  zdot[0] = c * q.a[0] + s * q.a[1] + x[5] * x[4];
  zdot[1] = -s * q.a[0] + c * q.a[1] - x[5] * x[3];
  zdot[2] = q.a[2];
}

// Torques with sum w_i tau_i^2 minimal (w empty: all 1) that give model m, of any formalism, the body
// accelerations zdot at state x. Every model is affine in the torques, xdot = a(x) + K(x) tau, so a and K are read
// off the generated rhs; the velocity rows of xdot must equal zdot (quasi) or the rate accelerations R zdot
// (Chaplygin, pseudo-inverse: rates = R z, body.hpp); then tau = W^-1 K^T (K W^-1 K^T)^-1 (target - a). For the
// quasi-velocity model with equal weights this is the generated inverse_dynamics, which is used (an uncontrollable
// layout's header has none: then this solve says that no torques give the motion).
inline void inverse_dynamics_of(const AnyModel& m, const std::vector<double>& c, const double* x, const double* zdot,
                                const std::vector<double>& w, double* tau) {
  if (m.is_quasi() && w.empty() && m.inverse_dynamics) return m.inverse_dynamics(x, zdot, c.data(), tau);
  const int nu = m.nu, nv = m.nx - 3;
  const Eigen::Vector3d zd(zdot[0], zdot[1], zdot[2]);
  const Eigen::VectorXd target = m.is_quasi() ? Eigen::VectorXd(zd) : Eigen::VectorXd(rates_of_body_velocity(m, c) * zd);
  std::vector<double> u(static_cast<size_t>(nu), 0.0), f(static_cast<size_t>(m.nx));
  m.rhs(x, u.data(), c.data(), f.data());
  const Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXd>(f.data() + 3, nv);
  Eigen::MatrixXd K(nv, nu);
  for (int j = 0; j < nu; ++j) {
    u.assign(static_cast<size_t>(nu), 0.0);
    u[static_cast<size_t>(j)] = 1.0;
    m.rhs(x, u.data(), c.data(), f.data());
    K.col(j) = Eigen::Map<const Eigen::VectorXd>(f.data() + 3, nv) - a;
  }
  Eigen::VectorXd winv = Eigen::VectorXd::Ones(nu);
  if (!w.empty()) winv = Eigen::Map<const Eigen::VectorXd>(w.data(), nu).cwiseInverse();
  const Eigen::MatrixXd KW = K * winv.asDiagonal();
  const Eigen::MatrixXd A = KW * K.transpose();
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
  if (ldlt.info() != Eigen::Success || ldlt.vectorD().minCoeff() <= 1e-12 * ldlt.vectorD().maxCoeff())
    throw std::runtime_error("no torques give this motion: the torque-to-acceleration map is rank deficient here");
  const Eigen::VectorXd t = KW.transpose() * ldlt.solve(target - a);
  for (int j = 0; j < nu; ++j) tau[j] = t(j);
}

struct PlanRow {
  double t;
  PoseSample pose;
  std::vector<double> tau, lambda;
};

// Torques and reactions (quasi-velocity models only; empty otherwise) along the trajectory at t = 0, dt, ..., t_end:
// minimum norm, or with sum w_i tau_i^2 minimal for the given weights (one per input, positive).
inline std::vector<PlanRow> plan(const AnyModel& m, const std::vector<double>& c, const PoseTrajectory& traj, double t_end,
                                 double dt, const std::vector<double>& weights = {}) {
  std::vector<PlanRow> rows;
  const long n = std::lround(t_end / dt);
  for (long k = 0; k <= n; ++k) {
    const double t = t_end * static_cast<double>(k) / static_cast<double>(n);  // ends exactly at t_end
    PlanRow r{t, traj(t), std::vector<double>(static_cast<size_t>(m.nu)), std::vector<double>(static_cast<size_t>(m.nw))};
    double q[6], zdot[3];
    body_motion(r.pose, q, zdot);
    const std::vector<double> x = state_from_body(m, c, q, q + 3);
    inverse_dynamics_of(m, c, x.data(), zdot, weights, r.tau.data());
    if (m.reactions) m.reactions(x.data(), r.tau.data(), c.data(), r.lambda.data());
    else r.lambda.clear();
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace omnigen
