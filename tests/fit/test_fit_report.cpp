// The library's whole run and its report (runtime/omnigen/fit_report.hpp: identify, FitReport::text, json): on a
// kiwi3 log simulated here from known parameters, identify() gives the estimates fit_parameters() gives (one
// thread each: Ceres' parallel sums round in the order the threads finish), its JSON carries those doubles
// exactly and its text states them; a request without free parameters evaluates the reference; a model without
// the regressor is refused with a message.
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
