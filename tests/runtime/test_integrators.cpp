// Integrators against closed forms: RK4's convergence order on the harmonic oscillator; DOPRI5's accuracy, its
// dense output and its error scaling with the tolerance; failures (finite-time blow-up) end in an error, not a hang;
// and the zeidis2019 exact model under the torques of Zeidis Eq. (102) against the first-principles reference
// (tests/data/reference/zz_fig4_exact_102.json, snapshots at t = 1, 2, 5, 10 s, 1e-8).
#include <doctest/doctest.h>

#include <cmath>

#include "omnigen/integrate.hpp"
#include "omnigen/model.hpp"
#include "zeidis2019.hpp"

using namespace omnigen;

namespace {
// x'' = -x with x(0) = 1, x'(0) = 0: x = cos t.
const Rhs oscillator = [](double, const Vec& x, Vec& f) {
  f.resize(2);
  f << x(1), -x(0);
};
Vec start() { return Vec::Unit(2, 0); }  // (1, 0)

using zeidis2019_model = omnigen::models::zeidis2019::model;
}  // namespace

TEST_CASE("RK4 converges with order 4") {
  double prev = 0, order = 0;
  for (int k = 0; k < 4; ++k) {
    const long steps = 50L << k;
    const Vec x = rk4(oscillator, 0, start(), 10.0 / static_cast<double>(steps), steps);
    const double e = std::abs(x(0) - std::cos(10.0));
    if (k > 0) order = std::log2(prev / e);
    prev = e;
  }
  CHECK(order == doctest::Approx(4).epsilon(0.05));
}

TEST_CASE("DOPRI5 meets its tolerance, with dense output, and its error scales like rtol") {
  std::vector<double> times;
  for (int i = 1; i <= 100; ++i) times.push_back(0.1 * i);
  double last_err = 0;
  for (double rtol : {1e-6, 1e-8, 1e-10}) {
    Dopri5Options opt;
    opt.rtol = rtol;
    opt.atol = Vec::Constant(2, rtol);
    Dopri5Stats st;
    const auto xs = dopri5(oscillator, 0, start(), times, opt, &st);
    REQUIRE(xs.size() == times.size());
    double err = 0;
    for (size_t i = 0; i < times.size(); ++i) err = std::max(err, std::abs(xs[i](0) - std::cos(times[i])));
    // Local error control gives a global error a small multiple of rtol over 10 time units.
    CHECK(err <= 100 * rtol);
    // Far fewer steps than output times at loose tolerance: the outputs come from the dense interpolant.
    if (rtol == 1e-6) CHECK(st.steps < 100);
    if (last_err > 0) CHECK(err < last_err);
    last_err = err;
  }
}

TEST_CASE("a finite-time blow-up stops with an error, never a hang") {
  // x' = x^2, x(0) = 1: x = 1/(1 - t) blows up at t = 1.
  const Rhs blowup = [](double, const Vec& x, Vec& f) {
    f.resize(1);
    f(0) = x(0) * x(0);
  };
  CHECK_THROWS_AS(dopri5(blowup, 0, Vec::Constant(1, 1.0), {2.0}), IntegrationError);
  CHECK_THROWS_AS(rk4(blowup, 0, Vec::Constant(1, 1.0), 0.1, 30), IntegrationError);
}

TEST_CASE("zeidis2019 under torques (102) from rest: DOPRI5 on the generated header vs the reference") {
  static_assert(GeneratedModel<zeidis2019_model>);
  const Prepared<zeidis2019_model> model;
  const double u[4] = {0.05, 0.25, -0.05, 0.2};
  const Rhs f = [&](double, const Vec& x, Vec& xdot) {
    xdot.resize(6);
    model.rhs(x.data(), u, xdot.data());
  };
  Dopri5Options opt;
  opt.rtol = 1e-12;
  opt.atol = Vec::Constant(6, 1e-12);
  const auto xs = dopri5(f, 0, Vec::Zero(6), {1, 2, 5, 10}, opt);
  // snapshots_tight_tolerance of zz_fig4_exact_102.json: (x_c, y_c, psi).
  const double ref[4][3] = {{0.22617725672576994, 0.361243098586712, 7.248244314155018},
                            {-0.00718204375143122, 0.23034653308929715, 28.992977256620076},
                            {0.07358679998050693, 0.3575241118132262, 181.20610785387532},
                            {0.0479106407043286, 0.31088121933308877, 724.8244314155025}};
  for (int k = 0; k < 4; ++k) {
    INFO("snapshot ", k);
    CHECK(std::abs(xs[static_cast<size_t>(k)](0) - ref[k][0]) <= 1e-8);
    CHECK(std::abs(xs[static_cast<size_t>(k)](1) - ref[k][1]) <= 1e-8);
    CHECK(std::abs(xs[static_cast<size_t>(k)](2) - ref[k][2]) <= 1e-8 * ref[k][2]);
  }
}
