// Time scaling of a planned path so that no wheel slips (issue 17, docs/contact.md): the same geometric path q(s),
// s in [0, T] the original time, run with a new timing s(t), 0 < ds/dt <= 1, as fast as the friction cones allow:
// every wheel with mu keeps u_i = |F_i| / (mu_i N_i) <= U.
//
// Along the path the velocities are q'(s) sdot and the accelerations q'(s) sddot + q''(s) sdot^2 (' = d/ds; q'
// and q'' are the original trajectory's velocity and acceleration). The model is affine in accelerations and
// torques and, without axle friction, quadratic in the velocities, so at each path point the ground forces and the
// normal loads are affine in (u, x) = (sddot, sdot^2): F_i = A u + B x + E, N_i = C u + D x + G. The coefficients
// are read off the generated inverse dynamics and contact routines at three probes (a fourth checks the affinity;
// forces that are not, as with axle friction under weighted torques, are refused), nothing is re-derived. (Under
// the minimum-norm torques the generated inverse dynamics compensates axle friction wheel by wheel, so it does not
// reach the ground.) Each cone |F_i| <= U mu_i N_i is then convex in (u, x), and along a line in (u, x) it admits an
// interval of u in closed form.
//
// The scheme is the reachability form of TOPP (time-optimal path parameterisation) on a grid s_0 .. s_N, u
// constant on each interval, x_{k+1} = x_k + 2 u_k ds, every interval's u admissible at both of its ends (at s_k
// with x_k and at s_{k+1} with x_{k+1}: a u admissible at one end only would let the grid cheat where q' is
// small, e.g. where the original trajectory starts from rest):
//  1. the velocity limit: the largest x <= 1 at which some u is admissible;
//  2. backward: beta_k = the largest x_k <= limit_k from which an admissible u lands x_{k+1} in
//     [min_speed^2, beta_{k+1}] (the controllable set is the interval [min_speed^2, beta_k]);
//  3. forward from x_0 = beta_0, each interval with the largest such u.
// The forward profile is the pointwise fastest one of the grid problem: slower than the original only where the
// cones demand it. A static load outside its cone (at rest, u = x = 0) is an error: no speed meets U there. A path
// the original timing already keeps inside the cones at every grid point comes back unchanged (sdot = 1, s = t).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "omnigen/any_model.hpp"
#include "omnigen/contact.hpp"
#include "omnigen/plan.hpp"

namespace omnigen {

// U cannot be met even at vanishing speed (a static load outside its cone: lift-off), the forces are not quadratic in
// the speed, or the model has no contact routines or no wheel with mu: the message says which.
struct TimeScalingError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct TimeScalingOptions {
  double max_utilisation = 1;     // U > 0
  int intervals = 2000;           // grid intervals over [0, T]
  double min_speed = 1e-6;        // slowest sdot tried: below it U counts as unreachable
  std::vector<double> weights;    // torque weights as in plan() (empty: minimum norm)
};

// The new timing: at the grid points s[k] the new time t[k] and sdot[k]; sddot[k] is constant on [t[k], t[k+1]].
struct TimeScaling {
  double path_end = 0, duration = 0;  // T and the new duration
  bool unchanged = false;             // the original timing already meets U: s(t) = t
  std::vector<double> s, t, sdot, sddot;
  double min_sdot = 1, min_sdot_time = 0;  // the slowest point, in the new time

  // s, ds/dt, d2s/dt2 at new time tau in [0, duration].
  void at(double tau, double& s_, double& sd, double& sdd) const {
    if (unchanged) {
      s_ = std::clamp(tau, 0.0, path_end), sd = 1, sdd = 0;
      return;
    }
    if (tau >= duration) {  // exactly the path's end
      s_ = path_end, sd = sdot.back(), sdd = sddot.back();
      return;
    }
    tau = std::max(tau, 0.0);
    size_t k = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), tau) - t.begin());
    k = std::min(k == 0 ? 0 : k - 1, sddot.size() - 1);
    const double h = tau - t[k];
    sdd = sddot[k];
    sd = sdot[k] + sdd * h;
    s_ = std::clamp(s[k] + sdot[k] * h + 0.5 * sdd * h * h, s[k], s[k + 1]);
  }
};

namespace time_scaling_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The sddot with |A sddot + B| <= k (C sddot + D) (A, B in the plane), as [lo, hi] (lo > hi: none). The set is an
// interval: h(u) = |A u + B| - k (C u + D) is convex. On the half-line C u + D >= 0 it is {q(u) <= 0} with
// q(u) = |A u + B|^2 - k^2 (C u + D)^2 = a u^2 + 2 b u + c0; a root of q off that half-line belongs to the mirrored
// cone and is not a boundary.
inline void cone_interval(const double A[2], const double B[2], double C, double D, double k, double& lo, double& hi) {
  lo = -kInf, hi = kInf;
  const double a = A[0] * A[0] + A[1] * A[1] - k * k * C * C, b = A[0] * B[0] + A[1] * B[1] - k * k * C * D,
               c0 = B[0] * B[0] + B[1] * B[1] - k * k * D * D;
  auto in_half = [&](double u) { return C * u + D >= 0; };
  auto half_line = [&](double& l, double& h) {  // C u + D >= 0
    l = -kInf, h = kInf;
    if (C > 0) l = -D / C;
    else if (C < 0) h = -D / C;
    else if (D < 0) l = kInf, h = -kInf;
  };
  if (a == 0) {  // q linear: 2 b u + c0 <= 0
    double l, h;
    half_line(l, h);
    if (b > 0) h = std::min(h, -c0 / (2 * b));
    else if (b < 0) l = std::max(l, -c0 / (2 * b));
    else if (c0 > 0) l = kInf, h = -kInf;
    lo = l, hi = h;
    return;
  }
  const double disc = b * b - a * c0;
  if (disc < 0) {
    if (a > 0) lo = kInf, hi = -kInf;  // q > 0 everywhere: outside the cone
    else half_line(lo, hi);            // q < 0 everywhere: inside wherever N >= 0
    return;
  }
  // Roots without cancellation: w = -(b + sign(b) sqrt(disc)), roots w / a and c0 / w.
  const double w = -(b + std::copysign(std::sqrt(disc), b));
  double r1 = w / a, r2 = w != 0 ? c0 / w : w / a;
  if (r1 > r2) std::swap(r1, r2);
  if (a > 0) {  // q <= 0 between the roots, all on one side of C u + D = 0 (q > 0 there unless it is a root)
    if (in_half(0.5 * (r1 + r2))) lo = r1, hi = r2;
    else lo = kInf, hi = -kInf;
    return;
  }
  // a < 0 (so |A| < k |C|, C != 0): on the half-line h is monotone and crosses zero once; the other root of q is
  // the mirrored cone's (C u + D < 0). Should rounding put both roots off the half-line, its end is the boundary.
  double l, h;
  half_line(l, h);
  if (C > 0) lo = in_half(r2) ? r2 : (in_half(r1) ? r1 : l), hi = kInf;
  else lo = -kInf, hi = in_half(r1) ? r1 : (in_half(r2) ? r2 : h);
}

inline std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace time_scaling_detail

// One wheel's cone at a path point, in the variables u = sddot and x = sdot^2: the ground force is A u + B x + E,
// the normal load C u + D x + G, and the cone is |F| <= k N, k = U mu.
struct WheelCone {
  double A[2], B[2], E[2], C, D, G, k;
  int wheel;
};

// Evaluates the cones along the path: model m (with contact routines), prepared constants c.
class PathCones {
 public:
  PathCones(const AnyModel& m, const std::vector<double>& c, double U, std::vector<double> weights)
      : m_(m), c_(c), U_(U), weights_(std::move(weights)), tau_(static_cast<size_t>(m.nu)),
        F_(4, std::vector<double>(2 * static_cast<size_t>(m.nw))), N_(4, std::vector<double>(static_cast<size_t>(m.nw))),
        mu_(static_cast<size_t>(m.nw)) {
    if (m.surface != "plane")  // a sphere model's forces are 3-vectors, and its plans are turns, not pose paths
      throw TimeScalingError("the model of " + m.spec + " rolls on a " + m.surface + ": time scaling is for plane vehicles");
    if (!has_contact(m))
      throw TimeScalingError("the " + m.formalism + " model of " + m.spec +
                             " has no contact routines (time scaling needs the quasi-velocity or Chaplygin model of a plane vehicle)");
    m.friction_coefficients(c.data(), mu_.data());
    bool any = false;
    for (size_t i = 0; i < mu_.size(); ++i) any = any || (m.mu_given[i] && mu_[i] > 0);
    if (!any) throw TimeScalingError("no wheel of " + m.spec + " has a friction coefficient mu: nothing to limit");
  }

  // Ground forces F (2 nw) and loads N (nw) at path point q = traj(s) moving with sdot, sddot, at the torques of
  // plan() (the model's own state: quasi-velocity or Chaplygin, the same forces along the same motion).
  void forces(const PoseSample& q, double sd, double sdd, double* F, double* N) {
    PoseSample p = q;
    for (int i = 0; i < 3; ++i) p.v[i] = q.v[i] * sd, p.a[i] = q.v[i] * sdd + q.a[i] * sd * sd;
    double q6[6], zdot[3];
    body_motion(p, q6, zdot);  // pose and body velocities: the quasi-velocity state
    const std::vector<double> x = m_.is_quasi() ? std::vector<double>(q6, q6 + 6) : state_from_body(m_, c_, q6, q6 + 3);
    inverse_dynamics_of(m_, c_, x.data(), zdot, weights_, tau_.data());
    m_.contact_forces(x.data(), tau_.data(), c_.data(), F);
    m_.normal_loads(x.data(), tau_.data(), c_.data(), N);
  }

  // The cones of the wheels with mu at path point q (s = the original time s_at, for messages), from the model at
  // (u, x) = (0, 0), (1, 0), (0, 1); a fourth evaluation at (1/2, 1/4) checks that the forces are affine in (u, x),
  // i.e. quadratic in the speed: axle friction that reaches the ground (a term in sdot or tanh(rate / eps)) is not.
  std::vector<WheelCone> cones(const PoseSample& q, double s_at) {
    const double probe[4][2] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0.25}};
    for (int j = 0; j < 4; ++j) forces(q, std::sqrt(probe[j][1]), probe[j][0], F_[j].data(), N_[j].data());
    std::vector<WheelCone> out;
    double scale = 0, misfit = 0;
    for (size_t i = 0; i < mu_.size(); ++i) {
      for (size_t r = 2 * i; r < 2 * i + 2; ++r) {
        const double pred = F_[0][r] + 0.5 * (F_[1][r] - F_[0][r]) + 0.25 * (F_[2][r] - F_[0][r]);
        misfit = std::max(misfit, std::abs(F_[3][r] - pred));
        for (int j = 0; j < 4; ++j) scale = std::max(scale, std::abs(F_[static_cast<size_t>(j)][r]));
      }
      const double predN = N_[0][i] + 0.5 * (N_[1][i] - N_[0][i]) + 0.25 * (N_[2][i] - N_[0][i]);
      misfit = std::max(misfit, std::abs(N_[3][i] - predN));
      for (int j = 0; j < 4; ++j) scale = std::max(scale, std::abs(N_[static_cast<size_t>(j)][i]));
      if (!(m_.mu_given[i] && mu_[i] > 0)) continue;
      WheelCone w;
      for (size_t d = 0; d < 2; ++d) {
        w.E[d] = F_[0][2 * i + d], w.A[d] = F_[1][2 * i + d] - w.E[d], w.B[d] = F_[2][2 * i + d] - w.E[d];
      }
      w.G = N_[0][i], w.C = N_[1][i] - w.G, w.D = N_[2][i] - w.G, w.k = U_ * mu_[i], w.wheel = static_cast<int>(i);
      out.push_back(w);
    }
    // 1e-9 of the largest force or load: the probes are exact formulas evaluated in double.
    if (misfit > 1e-9 * std::max(scale, 1e-300))
      throw TimeScalingError("at s = " + time_scaling_detail::num(s_at) + " the ground forces of " + m_.spec +
                             " are not quadratic in the speed (axle friction under weighted torques?): time scaling needs "
                             "cones that are convex in (sddot, sdot^2)");
    return out;
  }
  double mu(size_t w) const { return mu_[w]; }

 private:
  const AnyModel& m_;
  const std::vector<double>& c_;
  double U_;
  std::vector<double> weights_, tau_;
  std::vector<std::vector<double>> F_, N_;
  std::vector<double> mu_;
};

namespace time_scaling_detail {

// The u = sddot admissible for the cones at a point where x = sdot^2 is x0 + slope u (slope 0: the start of an
// interval, x given; slope 2 ds: its end, reached from x0 with u), as [lo, hi] (lo > hi: none).
inline void admissible(const std::vector<WheelCone>& cones, double x0, double slope, double& lo, double& hi) {
  lo = -kInf, hi = kInf;
  for (const WheelCone& w : cones) {
    const double A[2] = {w.A[0] + slope * w.B[0], w.A[1] + slope * w.B[1]}, B[2] = {w.B[0] * x0 + w.E[0], w.B[1] * x0 + w.E[1]};
    double l, h;
    cone_interval(A, B, w.C + slope * w.D, w.D * x0 + w.G, w.k, l, h);
    lo = std::max(lo, l), hi = std::min(hi, h);
  }
}

}  // namespace time_scaling_detail

// The fastest timing of traj over [0, T] with ds/dt <= 1 that keeps every wheel with mu at utilisation <= U.
inline TimeScaling time_scale(const AnyModel& m, const std::vector<double>& c, const PoseTrajectory& traj, double T,
                              const TimeScalingOptions& opt) {
  using time_scaling_detail::admissible;
  using time_scaling_detail::num;
  if (!(opt.max_utilisation > 0) || !std::isfinite(opt.max_utilisation))
    throw std::invalid_argument("time_scale: the utilisation limit must be a positive number");
  if (!(T > 0) || opt.intervals < 1 || !(opt.min_speed > 0 && opt.min_speed < 1))
    throw std::invalid_argument("time_scale: expected T > 0, intervals >= 1 and 0 < min_speed < 1");
  PathCones path(m, c, opt.max_utilisation, opt.weights);
  const size_t n = static_cast<size_t>(opt.intervals);
  const double ds = T / static_cast<double>(n), x_min = opt.min_speed * opt.min_speed;
  TimeScaling r;
  r.path_end = T;
  r.s.resize(n + 1);
  std::vector<std::vector<WheelCone>> cone(n + 1);
  for (size_t k = 0; k <= n; ++k) {
    r.s[k] = k == n ? T : T * static_cast<double>(k) / static_cast<double>(n);
    cone[k] = path.cones(traj(r.s[k]), r.s[k]);
    // At rest (x = 0, u = 0) every static load must lie in its cone: |E| <= k G.
    for (const WheelCone& w : cone[k]) {
      const double f = std::hypot(w.E[0], w.E[1]);
      if (f > w.k * w.G || !(w.G > 0))
        throw TimeScalingError("utilisation " + num(opt.max_utilisation) + " cannot be met even at vanishing speed: at s = " +
                               num(r.s[k]) + " wheel " + m.wheel_names[static_cast<size_t>(w.wheel)] + " at rest has normal load " +
                               num(w.G) + " N and ground force " + num(f) + " N" +
                               (w.G > 0 ? " (utilisation " + num(f / (path.mu(static_cast<size_t>(w.wheel)) * w.G)) + ")"
                                        : ": it lifts off (the static load is outside the cone)"));
    }
  }
  const int iterations = 60;  // bisection steps
  // Largest x in [x_min, cap] with ok(x), given ok(x_min); the admissible sets are intervals (convexity).
  auto largest = [&](double cap, const auto& ok) {
    if (ok(cap)) return cap;
    double a = x_min, b = cap;
    for (int it = 0; it < iterations && b - a > 1e-15 * b; ++it) {
      const double mid = 0.5 * (a + b);
      (ok(mid) ? a : b) = mid;
    }
    return a;
  };

  // 1. Velocity limit (in x = sdot^2), capped at 1: some u admissible at the point.
  std::vector<double> limit(n + 1);
  for (size_t k = 0; k <= n; ++k)
    limit[k] = largest(1.0, [&](double x) {
      double lo, hi;
      admissible(cone[k], x, 0, lo, hi);
      return lo <= hi;
    });

  // 2. Backward: the u at s_k that are admissible there (x) and at s_k+1 (x + 2 ds u), and land in [x_min, beta_k+1].
  std::vector<double> beta(n + 1);
  beta[n] = limit[n];
  auto window = [&](size_t k, double x, double& lo, double& hi) {
    double l2, h2;
    admissible(cone[k], x, 0, lo, hi);
    admissible(cone[k + 1], x, 2 * ds, l2, h2);
    lo = std::max({lo, l2, (x_min - x) / (2 * ds)});
    hi = std::min({hi, h2, (beta[k + 1] - x) / (2 * ds)});
  };
  for (size_t k = n; k-- > 0;) {
    auto ok = [&](double x) {
      double lo, hi;
      window(k, x, lo, hi);
      return lo <= hi;
    };
    if (!ok(x_min))
      throw TimeScalingError("utilisation " + num(opt.max_utilisation) + " cannot be met: at s = " + num(r.s[k]) +
                             " not even the slowest speed (ds/dt = " + num(opt.min_speed) + ") can continue along the path");
    beta[k] = largest(limit[k], ok);
  }

  // 3. Forward from the fastest start, each step with the largest u of its window.
  bool all_one = true;
  for (size_t k = 0; k <= n; ++k) all_one = all_one && beta[k] == 1;
  std::vector<double> x(n + 1);
  x[0] = beta[0];
  for (size_t k = 0; k < n; ++k) {
    double lo, hi;
    window(k, x[k], lo, hi);
    const double u = all_one ? 0.0 : hi;  // all_one: the original timing, exactly (not by rounding)
    x[k + 1] = std::clamp(x[k] + 2 * ds * u, x_min, beta[k + 1]);
  }
  r.sdot.resize(n + 1);
  for (size_t k = 0; k <= n; ++k) r.sdot[k] = std::sqrt(x[k]);
  r.sddot.assign(n, 0.0);
  if (all_one) {
    r.unchanged = true;
    r.t = r.s, r.duration = T;
    return r;
  }
  // New times: constant sddot on each interval, dt = 2 ds / (sdot_k + sdot_k+1), sddot = (sdot_k+1 - sdot_k) / dt.
  r.t.assign(n + 1, 0.0);
  for (size_t k = 0; k < n; ++k) {
    const double dt = 2 * (r.s[k + 1] - r.s[k]) / (r.sdot[k] + r.sdot[k + 1]);
    r.t[k + 1] = r.t[k] + dt;
    r.sddot[k] = (r.sdot[k + 1] - r.sdot[k]) / dt;
  }
  r.duration = r.t[n];
  r.min_sdot = 1;
  for (size_t k = 0; k <= n; ++k)
    if (r.sdot[k] < r.min_sdot) r.min_sdot = r.sdot[k], r.min_sdot_time = r.t[k];
  return r;
}

// The path run with the new timing: q(s(t)), velocity q' sdot, acceleration q' sddot + q'' sdot^2.
inline PoseTrajectory scaled_trajectory(const PoseTrajectory& traj, const TimeScaling& ts) {
  return [traj, ts](double t) {
    double s, sd, sdd;
    ts.at(t, s, sd, sdd);
    const PoseSample q = traj(s);
    PoseSample p = q;
    for (int i = 0; i < 3; ++i) p.v[i] = q.v[i] * sd, p.a[i] = q.v[i] * sdd + q.a[i] * sd * sd;
    return p;
  };
}

}  // namespace omnigen
