// Pose trajectories from samples (cubic smoothing spline), inputs as time series, and closed-loop tracking.
// Independent references: the spline's defining properties (interpolation, C2 joins, exactness on straight lines,
// O(h^2) convergence of the second derivative to a known function), Borisov Eq. 4.7 in closed form, and the linear
// error dynamics e'' + kd e' + kp e = 0 that computed torque must produce on the exact model.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "omnigen/input_series.hpp"
#include "omnigen/plan.hpp"
#include "omnigen/spline.hpp"
#include "omnigen/track.hpp"
#include "zeidis2019.hpp"

using namespace omnigen;

namespace {

std::vector<double> grid(double a, double b, double h) {
  std::vector<double> t;
  for (long k = 0; k <= std::lround((b - a) / h); ++k) t.push_back(a + static_cast<double>(k) * h);
  return t;
}

// Largest |f'' - truth''| of the interpolating spline of sin(2t) on [0, 3] over the interior [0.5, 2.5].
double accel_error(double h) {
  const auto t = grid(0, 3, h);
  std::vector<double> y;
  for (double s : t) y.push_back(std::sin(2 * s));
  const SmoothingSpline sp(t, y, 0);
  double worst = 0;
  for (double s = 0.5; s <= 2.5; s += 0.0123) {
    double f, df, ddf;
    sp.eval(s, f, df, ddf);
    worst = std::max(worst, std::abs(ddf + 4 * std::sin(2 * s)));
  }
  return worst;
}

}  // namespace

TEST_CASE("smoothing spline: interpolates at alpha = 0 with C2 joins, is exact on lines, converges") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> t = {0}, y;
  for (int k = 0; k < 30; ++k) t.push_back(t.back() + 0.05 + 0.1 * (U(rng) + 1));  // uneven spacing
  for (size_t k = 0; k < t.size(); ++k) y.push_back(U(rng));
  const SmoothingSpline sp(t, y, 0);
  for (size_t k = 1; k + 1 < t.size(); ++k) {
    double f, df, ddf, fl, dfl, ddfl;
    sp.eval(t[k], f, df, ddf);
    sp.eval(t[k] - 1e-12, fl, dfl, ddfl);  // the cubic of the interval on the left, at its right end
    CHECK(f == doctest::Approx(y[k]).epsilon(1e-12));
    // Values, slopes and curvatures join: the 1e-12 offset times the next derivative (the third, up to ~1e4 for
    // these random samples) leaves ~1e-8, against curvatures of order 100 that a broken join would jump by.
    CHECK(std::abs(fl - f) < 1e-9);
    CHECK(std::abs(dfl - df) < 1e-9);
    CHECK(std::abs(ddfl - ddf) < 1e-6);
  }
  // A straight line has no curvature to penalise: reproduced for any alpha.
  std::vector<double> line;
  for (double s : t) line.push_back(0.3 - 2 * s);
  for (double alpha : {0.0, 1.0, 1e3}) {
    const SmoothingSpline sl(t, line, alpha);
    double f, df, ddf;
    sl.eval(1.234, f, df, ddf);
    CHECK(f == doctest::Approx(0.3 - 2 * 1.234).epsilon(1e-10));
    CHECK(df == doctest::Approx(-2).epsilon(1e-10));
    CHECK(std::abs(ddf) < 1e-9);
  }
  // Second derivative of a cubic spline interpolant: O(h^2) away from the (natural) ends.
  const double e1 = accel_error(0.02), e2 = accel_error(0.01);
  MESSAGE("spline acceleration error: h = 0.02: " << e1 << ", h = 0.01: " << e2 << ", ratio " << e1 / e2);
  CHECK(e2 < 1e-3);
  CHECK(e1 / e2 > 3.5);  // 4 for order 2
}

TEST_CASE("smoothing spline: at alpha > 0 the knot values solve (I + alpha Q R^-1 Q^T) g = y, with C2 joins") {
  // Green & Silverman Thm 2.1 written densely, independently of the banded solve in spline.hpp.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<double> t = {0}, y;
  for (int k = 0; k < 12; ++k) t.push_back(t.back() + 0.1 + 0.2 * U(rng));
  for (size_t k = 0; k < t.size(); ++k) y.push_back(std::sin(3 * t[k]) + 0.1 * U(rng));
  const int n = static_cast<int>(t.size());
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, n - 2), R = Eigen::MatrixXd::Zero(n - 2, n - 2);
  for (int j = 1; j + 1 < n; ++j) {
    const double h0 = t[static_cast<size_t>(j)] - t[static_cast<size_t>(j - 1)], h1 = t[static_cast<size_t>(j + 1)] - t[static_cast<size_t>(j)];
    Q(j - 1, j - 1) = 1 / h0, Q(j, j - 1) = -1 / h0 - 1 / h1, Q(j + 1, j - 1) = 1 / h1;
    R(j - 1, j - 1) = (h0 + h1) / 3;
    if (j + 2 < n) R(j - 1, j) = R(j, j - 1) = h1 / 6;
  }
  const double alpha = 0.01;
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) + alpha * Q * R.inverse() * Q.transpose();
  const Eigen::VectorXd g = A.lu().solve(Eigen::Map<const Eigen::VectorXd>(y.data(), n));
  const SmoothingSpline sp(t, y, alpha);
  double moved = 0;
  for (int k = 0; k < n; ++k) {
    double f, df, ddf;
    sp.eval(t[static_cast<size_t>(k)], f, df, ddf);
    CHECK(f == doctest::Approx(g(k)).epsilon(1e-10));
    moved = std::max(moved, std::abs(f - y[static_cast<size_t>(k)]));
    if (k > 0 && k + 1 < n) {
      double fl, dfl, ddfl;
      sp.eval(t[static_cast<size_t>(k)] - 1e-12, fl, dfl, ddfl);
      CHECK(std::abs(dfl - df) < 1e-9);
      CHECK(std::abs(ddfl - ddf) < 1e-7);
    }
  }
  CHECK(moved > 1e-3);  // it smooths: the curve leaves the samples
  CHECK_THROWS_AS(SmoothingSpline({0, 1, 1, 2}, {0, 1, 2, 3}, 0), std::invalid_argument);
  CHECK_THROWS_AS(SmoothingSpline({0, 1, 2}, {0, 1, 2}, -1), std::invalid_argument);
}

TEST_CASE("smoothing spline: alpha > 0 filters noise that interpolation keeps") {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 1e-3);
  const auto t = grid(0, 3, 0.01);
  std::vector<double> y;
  for (double s : t) y.push_back(std::sin(2 * s) + noise(rng));
  auto accel_rms = [&](double alpha) {
    const SmoothingSpline sp(t, y, alpha);
    double sum = 0;
    int n = 0;
    for (double s = 0.5; s <= 2.5; s += 0.0123, ++n) {
      double f, df, ddf;
      sp.eval(s, f, df, ddf);
      sum += (ddf + 4 * std::sin(2 * s)) * (ddf + 4 * std::sin(2 * s));
    }
    return std::sqrt(sum / n);
  };
  const double raw = accel_rms(0), smooth = accel_rms(1e-6);
  MESSAGE("acceleration RMS error with 1 mm noise: interpolating " << raw << ", alpha = 1e-6 " << smooth);
  CHECK(smooth < raw / 10);
}

TEST_CASE("planning from sampled poses (Eq. 4.7 every 2 ms) gives the torques of the closed form") {
  const AnyModel m = omnigen::any_model(omnigen::models::zeidis2019::table);
  std::vector<double> c(static_cast<size_t>(m.nc) + 1);
  m.prepare(m.default_params.data(), c.data());
  const PoseTrajectory exact = sine(0.1, 1.0);
  CsvTable table;
  table.path = "samples";
  table.names = {"t", "x", "y", "phi"};
  table.columns.resize(4);
  for (double t : grid(0, 1, 0.002)) {
    const PoseSample q = exact(t);
    table.columns[0].push_back(t);
    for (int i = 0; i < 3; ++i) table.columns[static_cast<size_t>(i + 1)].push_back(q.p[i]);
    table.lines.push_back(static_cast<long>(table.lines.size()) + 2);
  }
  const auto a = plan(m, c, exact, 1.0, 0.01), b = plan(m, c, spline_trajectory(table, 0), 1.0, 0.01);
  double peak = 0, worst = 0;
  for (size_t k = 0; k < a.size(); ++k)
    for (size_t i = 0; i < a[k].tau.size(); ++i) {
      peak = std::max(peak, std::abs(a[k].tau[i]));
      // The natural ends (f'' = 0) differ from Eq. 4.7's nonzero start and end accelerations: interior only.
      if (a[k].t >= 0.1 && a[k].t <= 0.9) worst = std::max(worst, std::abs(a[k].tau[i] - b[k].tau[i]));
    }
  MESSAGE("spline vs closed-form torques, t in [0.1, 0.9]: max difference " << worst << " N m (peak " << peak << ")");
  CHECK(worst < 1e-4 * peak);
}

TEST_CASE("input series: zero-order hold and linear interpolation, held outside the samples") {
  CsvTable table;
  table.path = "inputs";
  table.names = {"t", "tau_fr"};
  table.columns = {{0.0, 1.0, 3.0}, {2.0, 4.0, 0.0}};
  table.lines = {2, 3, 4};
  const std::vector<std::string> names = {"tau_fl", "tau_fr"};
  const InputSeries zoh(table, names, {0.5, 9}, Hold::zero_order), lin(table, names, {0.5, 9}, Hold::linear);
  double u[2];
  zoh.at(0.5, u);
  CHECK(u[0] == 0.5);  // no column: the fixed value
  CHECK(u[1] == 2.0);
  zoh.at(1.0, u);
  CHECK(u[1] == 4.0);  // a sample time takes the new value
  lin.at(2.0, u);
  CHECK(u[1] == doctest::Approx(2.0));
  lin.at(0.25, u);
  CHECK(u[1] == doctest::Approx(2.5));
  lin.at(-1, u);
  CHECK(u[1] == 2.0);
  lin.at(10, u);
  CHECK(u[1] == 0.0);
  table.names[1] = "tau_xx";
  CHECK_THROWS_WITH_AS(InputSeries(table, names, {0, 0}, Hold::linear),
                       "inputs:1: error: unknown column 'tau_xx' (expected t and inputs among: tau_fl, tau_fr)", UserError);
}

TEST_CASE("closed-loop tracking from off the trajectory: the pose error obeys e'' + kd e' + kp e = 0") {
  const AnyModel m = omnigen::any_model(omnigen::models::zeidis2019::table);
  std::vector<double> c(static_cast<size_t>(m.nc) + 1);
  m.prepare(m.default_params.data(), c.data());
  const PoseTrajectory ref = sine(0.1, 1.0);
  double x[6], zdot[3];
  body_motion(ref(0), x, zdot);
  const double e0[3] = {0.05, -0.03, 0.1};
  Vec x0 = Eigen::Map<const Vec>(x, 6);
  for (int i = 0; i < 3; ++i) x0(i) -= e0[i];  // e = ref - actual; velocities start on the trajectory
  TrackingGains k;  // critically damped, w = 5 rad/s: e(t) = e0 (1 + w t) exp(-w t)
  k.kp = 25, k.kd = 10;
  const std::vector<double> ts = {0, 0.25, 0.5, 1.0, 2.0};
  SimulateOptions opt;
  opt.rtol = 1e-11;
  const auto xs = track(m, c, ref, k, x0, ts, opt);
  for (size_t j = 0; j < ts.size(); ++j) {
    const PoseSample r = ref(ts[j]);
    for (int i = 0; i < 3; ++i) {
      const double expect = e0[i] * (1 + 5 * ts[j]) * std::exp(-5 * ts[j]);
      // Integration error only (rtol 1e-11 over 2 s).
      CHECK(std::abs((r.p[i] - xs[j](i)) - expect) < 1e-8);
    }
  }
}
