// Time scaling under the friction cones (runtime/omnigen/time_scaling.hpp, docs/contact.md) on Borisov's Example 2
// (Sec. 4.2, Eq. 4.7 with R = 0.1 m, l0 = 1 m, 1 s) on the bundled Mecanum vehicle with the spec's contact data,
// z_c = 0.06 m and mu_w = 0.5. The scaled plan is re-evaluated here without the library's chain rule: the poses
// q(s(t)) alone are differentiated by central differences in the new time, and the generated inverse dynamics and
// contact routines give the utilisation along them.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "borisov2015_mecanum.hpp"
#include "contact4.hpp"
#include "contact4_friction.hpp"
#include "omnigen/time_scaling.hpp"
#include "zeidis2019.hpp"
#include "contact4_chaplygin.hpp"
#include "zeidis2019_pinv.hpp"

using namespace omnigen;

namespace {

struct Prepared {
  AnyModel m;
  std::vector<double> c;
};

Prepared prepared(const ModelTable& t, std::vector<std::pair<std::string, double>> params = {}) {
  Prepared p{any_model(t), {}};
  std::vector<double> values = p.m.default_params;
  for (const auto& [name, v] : params) values[static_cast<size_t>(p.m.param(name))] = v;
  p.c.assign(static_cast<size_t>(p.m.nc) + 1, 0.0);
  p.m.prepare(values.data(), p.c.data());
  return p;
}

// The largest utilisation of any wheel with mu for pose p with velocity v and acceleration a (world frame), through
// the generated inverse dynamics (minimum-norm torques) and contact routines.
double max_util(const Prepared& P, const double p[3], const double v[3], const double a[3]) {
  const AnyModel& m = P.m;
  PoseSample q{{p[0], p[1], p[2]}, {v[0], v[1], v[2]}, {a[0], a[1], a[2]}};
  double x[6], zdot[3];
  body_motion(q, x, zdot);
  std::vector<double> tau(static_cast<size_t>(m.nu)), F(2 * static_cast<size_t>(m.nw)), N(static_cast<size_t>(m.nw)),
      mu(static_cast<size_t>(m.nw));
  m.inverse_dynamics(x, zdot, P.c.data(), tau.data());
  m.contact_forces(x, tau.data(), P.c.data(), F.data());
  m.normal_loads(x, tau.data(), P.c.data(), N.data());
  m.friction_coefficients(P.c.data(), mu.data());
  double worst = 0;
  for (size_t i = 0; i < N.size(); ++i)
    if (mu[i] > 0) worst = std::max(worst, std::hypot(F[2 * i], F[2 * i + 1]) / (mu[i] * N[i]));
  return worst;
}

// Utilisation along pose(t), t in [t0, t1], from central differences of the poses only (h = 1e-4 s: truncation
// h^2 |q''''| / 12 ~ 1e-6 of the accelerations here, rounding 1e-16 / h^2 ~ 1e-8).
template <class PoseOf>
double max_util_fd(const Prepared& P, const PoseOf& pose, double t0, double t1, int samples) {
  const double h = 1e-4;
  double worst = 0;
  for (int k = 0; k < samples; ++k) {
    const double t = t0 + (t1 - t0) * (k + 0.5) / samples;  // interior: the differences stay inside [t0, t1]
    if (t - h < t0 || t + h > t1) continue;
    double pm[3], p0[3], pp[3], v[3], a[3];
    pose(t - h, pm), pose(t, p0), pose(t + h, pp);
    for (int i = 0; i < 3; ++i) v[i] = (pp[i] - pm[i]) / (2 * h), a[i] = (pp[i] - 2 * p0[i] + pm[i]) / (h * h);
    worst = std::max(worst, max_util(P, p0, v, a));
  }
  return worst;
}

}  // namespace

TEST_CASE("time scaling: Borisov Example 2 at --max-utilisation 0.8 stays in the cones, ends at the same pose, is slower only where needed") {
  const Prepared P = prepared(models::borisov2015_mecanum::table);
  const PoseTrajectory traj = sine(0.1, 1.0);
  auto original = [&](double t, double p[3]) {
    const PoseSample q = traj(t);
    std::copy(q.p, q.p + 3, p);
  };
  // The original timing (1 s) exceeds U: the largest utilisation is 4.153 (docs/contact.md), far above 0.8.
  const double u_original = max_util_fd(P, original, 0.0, 1.0, 4000);
  INFO("original max utilisation ", u_original);
  CHECK(u_original > 4.1);
  CHECK(u_original < 4.2);

  TimeScalingOptions opt;
  opt.max_utilisation = 0.8;
  const TimeScaling ts = time_scale(P.m, P.c, traj, 1.0, opt);
  INFO("duration ", ts.duration);
  CHECK(!ts.unchanged);
  CHECK(ts.duration > 1.0);
  // 0 < ds/dt <= 1 at every grid point, s increasing, and from differences of s(t) between them.
  for (size_t k = 0; k < ts.sdot.size(); ++k) {
    CHECK(ts.sdot[k] > 0);
    CHECK(ts.sdot[k] <= 1.0);
  }
  for (size_t k = 1; k < ts.s.size(); ++k) CHECK(ts.t[k] > ts.t[k - 1]);
  double fd_max_rate = 0;
  for (int k = 0; k < 20000; ++k) {
    const double t0 = ts.duration * k / 20000.0, t1 = ts.duration * (k + 1) / 20000.0;
    double s0, s1, sd, sdd;
    ts.at(t0, s0, sd, sdd), ts.at(t1, s1, sd, sdd);
    fd_max_rate = std::max(fd_max_rate, (s1 - s0) / (t1 - t0));
    CHECK(s1 > s0);
  }
  CHECK(fd_max_rate <= 1.0 + 1e-12);  // rounding of the differences

  // The scaled plan, re-evaluated: poses q(s(t)) differentiated in t. Tolerance 0.2% of U: the cones are imposed
  // at the 2001 grid points (both one-sided accelerations); between them the path's coefficients move by O(ds)
  // (measured excess: below 1e-5 here), and the differences add ~1e-6.
  auto scaled = [&](double t, double p[3]) {
    double s, sd, sdd;
    ts.at(t, s, sd, sdd);
    original(s, p);
  };
  const double u_scaled = max_util_fd(P, scaled, 0.0, ts.duration, 20000);
  INFO("scaled max utilisation ", u_scaled);
  CHECK(u_scaled <= 0.8 * (1 + 2e-3));
  // As little extra time as the limit allows: the limit is reached (within 1%), not just respected.
  CHECK(u_scaled >= 0.8 * 0.99);

  // The same end pose, exactly: s reaches T at the new duration.
  double end[3], want[3];
  scaled(ts.duration, end), original(1.0, want);
  for (int i = 0; i < 3; ++i) CHECK(end[i] == want[i]);

  // Slower only where needed: faster than running the whole path uniformly slower (s = t / c) by the least c
  // that meets U (bisection on c with the same differences).
  double lo = 1, hi = 4;  // hi: utilisation ~4.153 / 16 < 0.8
  for (int it = 0; it < 30; ++it) {
    const double c = 0.5 * (lo + hi);
    auto uniform = [&](double t, double p[3]) { original(t / c, p); };
    (max_util_fd(P, uniform, 0.0, c, 2000) > 0.8 ? lo : hi) = c;
  }
  INFO("uniform slow-down to U: ", hi, " s");
  CHECK(ts.duration < hi);

  // The library's own derivatives of the scaled path (scaled_trajectory) agree with the differences.
  const PoseTrajectory chained = scaled_trajectory(traj, ts);
  for (double t : {0.1, 0.4, 0.77, 1.3}) {
    const double h = 1e-5;
    double pm[3], pp[3];
    scaled(t - h, pm), scaled(t + h, pp);
    const PoseSample q = chained(t);
    for (int i = 0; i < 3; ++i) CHECK(std::abs(q.v[i] - (pp[i] - pm[i]) / (2 * h)) <= 1e-7);
  }

  // The grid converges: a 4x finer grid changes the duration by less than 0.1%.
  opt.intervals = 8000;
  const TimeScaling fine = time_scale(P.m, P.c, traj, 1.0, opt);
  INFO("duration on 8000 intervals ", fine.duration);
  CHECK(std::abs(fine.duration - ts.duration) <= 1e-3 * ts.duration);
}

TEST_CASE("time scaling: a plan that already meets U keeps its timing exactly") {
  const Prepared P = prepared(models::borisov2015_mecanum::table);
  const PoseTrajectory traj = sine(0.1, 1.0);
  TimeScalingOptions opt;
  opt.max_utilisation = 5;  // above the original's 4.153
  const TimeScaling ts = time_scale(P.m, P.c, traj, 1.0, opt);
  CHECK(ts.unchanged);
  CHECK(ts.duration == 1.0);
  const PoseTrajectory same = scaled_trajectory(traj, ts);
  for (double t : {0.0, 0.123, 0.5, 0.999, 1.0}) {
    const PoseSample a = traj(t), b = same(t);
    for (int i = 0; i < 3; ++i) {
      CHECK(a.p[i] == b.p[i]);
      CHECK(a.v[i] == b.v[i]);
      CHECK(a.a[i] == b.a[i]);
    }
  }
  // The same torques row by row.
  const auto r0 = plan(P.m, P.c, traj, 1.0, 0.005), r1 = plan(P.m, P.c, same, ts.duration, 0.005);
  REQUIRE(r0.size() == r1.size());
  for (size_t k = 0; k < r0.size(); ++k) CHECK(r0[k].tau == r1[k].tau);
}

TEST_CASE("time scaling: U that no speed meets, and models it does not apply to, are errors") {
  // contact4 with its platform CoM at x = 0.5 m, beyond the wheels at x = +-0.22 m: at rest the rear wheels carry
  // negative loads (the lever rule), so no timing, however slow, keeps them in their cones.
  const Prepared tipped = prepared(models::contact4::table, {{"cx", 0.5}});
  TimeScalingOptions opt;
  opt.max_utilisation = 0.8;
  const PoseTrajectory traj = line_rotate(1.0, 1.0);
  std::string what;
  try {
    time_scale(tipped.m, tipped.c, traj, 1.0, opt);
  } catch (const TimeScalingError& e) {
    what = e.what();
  }
  INFO(what);
  CHECK(what.find("cannot be met even at vanishing speed") != std::string::npos);
  CHECK(what.find("lifts off") != std::string::npos);
  // The same vehicle with its own CoM is reachable (and comes out in the cones; no exception).
  const Prepared upright = prepared(models::contact4::table);
  CHECK_NOTHROW(time_scale(upright.m, upright.c, traj, 1.0, opt));

  // Axle friction: the minimum-norm torques compensate it wheel by wheel, so the ground forces, hence the timing,
  // are those of the vehicle without it (1e-9: the same cones up to rounding). Weighted torques shift part of the
  // friction into the constraint torques: forces not quadratic in the speed, refused.
  const Prepared rubbing = prepared(models::contact4_friction::table);
  const TimeScaling plain = time_scale(upright.m, upright.c, traj, 1.0, opt), rubbed = time_scale(rubbing.m, rubbing.c, traj, 1.0, opt);
  CHECK(!plain.unchanged);
  CHECK(std::abs(rubbed.duration - plain.duration) <= 1e-9 * plain.duration);
  TimeScalingOptions weighted = opt;
  weighted.weights = {1, 3, 1, 1};
  CHECK_THROWS_WITH_AS(time_scale(rubbing.m, rubbing.c, traj, 1.0, weighted), doctest::Contains("not quadratic in the speed"),
                       TimeScalingError);
  CHECK_NOTHROW(time_scale(upright.m, upright.c, traj, 1.0, weighted));

  // The Chaplygin header of the same vehicle: the same forces along the same motion, so the same timing.
  const Prepared chaplygin = prepared(models::contact4_chaplygin::table);
  const TimeScaling by_chaplygin = time_scale(chaplygin.m, chaplygin.c, traj, 1.0, opt);
  CHECK(std::abs(by_chaplygin.duration - plain.duration) <= 1e-9 * plain.duration);

  const Prepared no_mu = prepared(models::zeidis2019::table);
  CHECK_THROWS_WITH_AS(time_scale(no_mu.m, no_mu.c, traj, 1.0, opt), doctest::Contains("has a friction coefficient mu"),
                       TimeScalingError);
  const Prepared pinv = prepared(models::zeidis2019_pinv::table);
  CHECK_THROWS_WITH_AS(time_scale(pinv.m, pinv.c, traj, 1.0, opt), doctest::Contains("no contact routines"),
                       TimeScalingError);
  const Prepared P = prepared(models::borisov2015_mecanum::table);
  for (double bad : {0.0, -1.0, std::nan("")}) {
    opt.max_utilisation = bad;
    CHECK_THROWS_AS(time_scale(P.m, P.c, traj, 1.0, opt), std::invalid_argument);
  }
}

TEST_CASE("time scaling: the closed-form admissible interval of one cone matches a dense scan") {
  // |A u + B| <= k (C u + D) for random data, against sampling u on [-50, 50]: every sample inside the interval is
  // admissible and every sample outside is not (up to 1e-9 of the scale, for samples next to a boundary).
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(-1, 1);
  int nonempty = 0, unbounded = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double A[2] = {U(rng), U(rng)}, B[2] = {U(rng), U(rng)}, C = U(rng), D = U(rng), k = 0.2 + 2 * (U(rng) + 1);
    double lo, hi;
    time_scaling_detail::cone_interval(A, B, C, D, k, lo, hi);
    if (lo <= hi) ++nonempty;
    if (lo <= hi && (std::isinf(lo) || std::isinf(hi))) ++unbounded;
    for (int j = 0; j <= 2000; ++j) {
      const double u = -50 + 100.0 * j / 2000;
      const double h = std::hypot(A[0] * u + B[0], A[1] * u + B[1]) - k * (C * u + D);
      const bool inside = lo <= hi && u >= lo && u <= hi;
      const double scale = 1 + std::abs(u);
      if (inside) CHECK(h <= 1e-9 * scale);
      else CHECK(h >= -1e-9 * scale);
    }
  }
  // The random data cover all cases: empty, bounded and unbounded intervals.
  CHECK(nonempty > 50);
  CHECK(nonempty < 390);
  CHECK(unbounded > 20);
}
