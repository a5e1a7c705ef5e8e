// The library's whole run and its report (runtime/omnigen/fit_report.hpp: identify, FitReport::text, json): on a
// kiwi3 log simulated here from known parameters, identify() gives the estimates fit_parameters() gives (one
// thread each: Ceres' parallel sums round in the order the threads finish), its JSON carries those doubles
// exactly and its text states them; a request without free parameters evaluates the reference; a model without
// the regressor is refused with a message; a model whose state layout is not the plane's 6 and 3 (kiwi3 with an
// extra pose coordinate, through the dynamic-size path) gives kiwi3's estimates.
#include "omnigen/fit_report.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "kiwi3.hpp"
#include "support/synthetic_log.hpp"

using omnigen::AnyModel;
using omnigen::test::simulate_log;

TEST_CASE("identify: the estimates of fit_parameters, in the JSON to the last bit and in the text") {
  const AnyModel m = omnigen::any_model(omnigen::models::kiwi3::table);
  std::vector<double> truth = m.default_params;
  truth[0] *= 1.2, truth[1] *= 0.85;  // m0, J0
  omnigen::FitRequest rq;
  rq.logs = {simulate_log(m, truth, {6, 200, 0.3, 0, 0, 4})};
  rq.validation = {simulate_log(m, truth, {4, 200, 0.3, 0, 0, 5})};
  rq.free = {"m0", "J0"};
  rq.reference = m.default_params;
  rq.options.threads = 1;
  const omnigen::FitReport rep = omnigen::identify(m, rq);
  const omnigen::FitResult direct = omnigen::fit_parameters(m, rq.logs, rq.free, rq.reference, rq.options);
  REQUIRE(rep.result.converged);
  REQUIRE(rep.result.estimate.size() == 2);
  const nlohmann::json j = nlohmann::json::parse(rep.json());
  for (size_t k = 0; k < 2; ++k) {
    CHECK(rep.result.estimate[k] == direct.estimate[k]);
    CHECK(j["estimates"][rq.free[k]].get<double>() == rep.result.estimate[k]);
    CHECK(j["std_errors"][rq.free[k]].get<double>() == rep.result.std_error[k]);
    // Noise-free log of the model itself: the truth to the solver's tolerance.
    CHECK(rep.result.estimate[k] == doctest::Approx(truth[k]).epsilon(1e-6));
  }
  CHECK(j["model"] == "kiwi3");
  CHECK(j["converged"] == true);
  REQUIRE(j["validation"].size() == 1);
  // Open loop on a held-out run of the same model at the truth: the wheel angles followed (R^2 ~ 1).
  CHECK(j["validation"][0]["signals"]["angle_w1"]["r2"].get<double>() > 0.999);
  const std::string text = rep.text();
  CHECK(text.find("fit of kiwi3 to 1 log(s): converged") == 0);
  char line[64];
  std::snprintf(line, sizeof line, "  m0 = %.10g +- ", rep.result.estimate[0]);
  CHECK(text.find(line) != std::string::npos);
  CHECK(text.find("validation synthetic.csv, open loop from the first sample:") != std::string::npos);
}

TEST_CASE("identify: no free parameter evaluates the reference; a model without the regressor is refused") {
  AnyModel m = omnigen::any_model(omnigen::models::kiwi3::table);
  omnigen::FitRequest rq;
  rq.logs = {simulate_log(m, m.default_params, {3, 200, 0.3, 0, 0, 6})};
  rq.reference = m.default_params;
  const omnigen::FitReport rep = omnigen::identify(m, rq);
  CHECK(rep.result.message == "nothing fitted (--free none)");
  CHECK(rep.result.params == m.default_params);
  // The log is the model at these parameters: the segment-restart residuals are at the integrator's level.
  CHECK(rep.result.residual_rms.at("angle_w1") < 1e-6);
  m.regressor = nullptr;
  rq.free = {"m0"};
  CHECK_THROWS_WITH_AS(omnigen::fit_parameters(m, rq.logs, rq.free, rq.reference), doctest::Contains("has no inertial-parameter regressor"),
                       std::invalid_argument);
}

namespace {

// kiwi3 with a fourth pose coordinate d (x, y, phi, d, v1, v2, omega) that nothing moves: a layout other than the
// plane's 6 and 3, so the fit runs on dynamic sizes. Each routine drops d, calls kiwi3's and puts d's row back.
namespace seven {
namespace k = omnigen::models::kiwi3;
constexpr int nx = 7;
void six(const double* x, double* y) {
  for (int i = 0, j = 0; i < nx; ++i)
    if (i != 3) y[j++] = x[i];
}
void rhs(const double* x, const double* u, const double* c, double* f) {
  double y[6], g[6];
  six(x, y);
  k::table.rhs(y, u, c, g);
  for (int i = 0, j = 0; i < nx; ++i) f[i] = i == 3 ? 0.0 : g[j++];
}
void jac_x(const double* x, const double* u, const double* c, double* J) {  // row-major 7 x 7
  double y[6], G[36];
  six(x, y);
  k::table.jac_x(y, u, c, G);
  for (int r = 0, a = 0; r < nx; ++r, a += r != 4)
    for (int q = 0, b = 0; q < nx; ++q, b += q != 4) J[r * nx + q] = r == 3 || q == 3 ? 0.0 : G[a * 6 + b];
}
void jac_p(const double* x, const double* u, const double* p, const double* c, double* J) {  // row-major 7 x np
  const int np = k::table.np;
  double y[6];
  std::vector<double> G(static_cast<size_t>(6 * np));
  six(x, y);
  k::table.jac_p(y, u, p, c, G.data());
  for (int r = 0, a = 0; r < nx; ++r) {
    for (int q = 0; q < np; ++q) J[r * np + q] = r == 3 ? 0.0 : G[static_cast<size_t>(a * np + q)];
    a += r != 3;
  }
}
void wheel_rates(const double* x, const double* c, double* w) {
  double y[6];
  six(x, y);
  k::table.wheel_rates(y, c, w);
}
void regressor(const double* x, const double* zdot, const double* u, const double* p, double* Y, double* bu) {
  double y[6];
  six(x, y);
  k::table.regressor(y, zdot, u, p, Y, bu);
}
void inverse_dynamics(const double* x, const double* zdot, const double* c, double* u) {
  double y[6];
  six(x, y);
  k::table.inverse_dynamics(y, zdot, c, u);
}
}  // namespace seven

}  // namespace

TEST_CASE("a state layout other than the plane's (7 states, 4 of them pose): the same fit as kiwi3's") {
  const AnyModel m6 = omnigen::any_model(omnigen::models::kiwi3::table);
  AnyModel m7 = m6;
  m7.nx = 7;
  m7.state_names.insert(m7.state_names.begin() + 3, "d");
  m7.state_units.insert(m7.state_units.begin() + 3, "m");
  m7.rhs = seven::rhs, m7.jac_x = seven::jac_x, m7.jac_p = seven::jac_p, m7.wheel_rates = seven::wheel_rates;
  m7.regressor = seven::regressor, m7.inverse_dynamics = seven::inverse_dynamics, m7.rhs_jac_x = nullptr;
  std::vector<double> truth = m6.default_params;
  truth[0] *= 1.2, truth[1] *= 0.85;  // m0, J0
  const omnigen::FitLog log = simulate_log(m6, truth, {6, 200, 0.3, 0, 0, 7});
  omnigen::OutputErrorOptions opt;
  opt.threads = 1;
  const omnigen::FitResult r6 = omnigen::fit_parameters(m6, {log}, {"m0", "J0"}, m6.default_params, opt);
  const omnigen::FitResult r7 = omnigen::fit_parameters(m7, {log}, {"m0", "J0"}, m7.default_params, opt);
  REQUIRE(r7.converged);
  for (size_t k = 0; k < 2; ++k) {
    // Fixed-size and dynamic products round differently: the same estimate to far below its tolerance (1e-10).
    CHECK(r7.estimate[k] == doctest::Approx(r6.estimate[k]).epsilon(1e-9));
    CHECK(r7.std_error[k] == doctest::Approx(r6.std_error[k]).epsilon(1e-3));
    CHECK(r7.estimate[k] == doctest::Approx(truth[k]).epsilon(1e-6));
  }
  // Open loop at the reference (not the truth: its error is the signal, not rounding).
  const omnigen::OpenLoop o6 = omnigen::open_loop(m6, log, m6.default_params, opt), o7 = omnigen::open_loop(m7, log, m7.default_params, opt);
  REQUIRE(o6.signals.at("angle_w2").rms > 1e-3);
  CHECK(o7.signals.at("angle_w2").rms == doctest::Approx(o6.signals.at("angle_w2").rms).epsilon(1e-6));
}
