// Identification on synthetic logs simulated here with known parameters (zeidis2019, kiwi3, kiwi3 with axle
// friction): noise-free logs give the base parameters back to 1e-6; encoder quantisation and 1 % input noise
// keep them within 2 % with the truth inside 3 standard errors; m0 and m1 of zeidis2019 are reported as not
// separately identifiable; a friction log fitted without friction shows the misfit.
#include "omnigen/fit.hpp"
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "kiwi3.hpp"
#include "kiwi3_friction.hpp"
#include "support/synthetic_log.hpp"
#include "zeidis2019.hpp"

using omnigen::FitLog;
using omnigen::AnyModel;
using omnigen::test::LogOptions;
using omnigen::test::simulate_log;

namespace {

std::vector<double> base_of(void (*base)(const double*, double*), const std::vector<double>& p, int nb) {
  std::vector<double> b(static_cast<size_t>(nb));
  base(p.data(), b.data());
  return b;
}

bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

}  // namespace

TEST_CASE("zeidis2019, noise-free: base parameters to 1e-6; m0 and m1 not separately identifiable") {
  const AnyModel m = omnigen::any_model(omnigen::models::zeidis2019::table);
  std::vector<double> truth = m.default_params;
  truth[0] *= 1.15, truth[1] *= 0.8, truth[2] *= 1.2, truth[3] *= 0.9, truth[4] *= 1.3;  // m0 J0 m1 J1 J2
  const FitLog log = simulate_log(m, truth, {10, 200, 0.3, 0, 0, 1});
  const omnigen::FitResult r = omnigen::fit_parameters(m, {log}, {"m0", "J0", "m1", "J1", "J2"}, m.default_params);
  INFO(r.message);
  CHECK(r.converged);
  const std::vector<double> bt = base_of(omnigen::models::zeidis2019::base_parameters<double>, truth, 3);
  REQUIRE(r.base.size() == 3);
  for (int k = 0; k < 3; ++k) {
    INFO(r.base[static_cast<size_t>(k)].formula);
    CHECK(std::abs(r.base[static_cast<size_t>(k)].value / bt[static_cast<size_t>(k)] - 1) < 1e-6);
  }
  CHECK(r.base[0].formula == "m0 + 4*m1");
  CHECK(contains(r.unidentifiable, "m0"));
  CHECK(contains(r.unidentifiable, "m1"));
  CHECK_FALSE(contains(r.unidentifiable, "J1"));
}

TEST_CASE("kiwi3, noise-free and with encoder quantisation and 1 % input noise") {
  const AnyModel m = omnigen::any_model(omnigen::models::kiwi3::table);
  std::vector<double> truth = m.default_params;
  truth[0] *= 1.2, truth[1] *= 0.85, truth[3] *= 1.25;  // m0, J0, Ja
  const std::vector<std::string> free = {"m0", "J0", "Ja"};
  {
    const omnigen::FitResult r = omnigen::fit_parameters(m, {simulate_log(m, truth, {10, 200, 0.3, 0, 0, 2})}, free, m.default_params);
    CHECK(r.converged);
    for (size_t k = 0; k < free.size(); ++k) CHECK(std::abs(r.estimate[k] / truth[static_cast<size_t>(m.param(free[k]))] - 1) < 1e-6);
    CHECK(r.unidentifiable.empty());
  }
  // 4096 counts per revolution, 1 % (of the amplitude) white noise on the logged torques.
  const omnigen::FitResult r = omnigen::fit_parameters(m, {simulate_log(m, truth, {20, 200, 0.3, 4096, 0.01, 3})}, free, m.default_params);
  CHECK(r.converged);
  for (size_t k = 0; k < free.size(); ++k) {
    const double t = truth[static_cast<size_t>(m.param(free[k]))];
    INFO(free[k], " estimate ", r.estimate[k], " +- ", r.std_error[k], " truth ", t);
    CHECK(std::abs(r.estimate[k] / t - 1) < 0.02);
    CHECK(std::abs(r.estimate[k] - t) < 3 * r.std_error[k]);
    CHECK(r.std_error[k] > 0);
  }
}

TEST_CASE("a friction log: the model without friction misfits, with friction it fits") {
  const AnyModel mf = omnigen::any_model(omnigen::models::kiwi3_friction::table);
  const AnyModel m0 = omnigen::any_model(omnigen::models::kiwi3::table);
  std::vector<double> truth = mf.default_params;
  truth[static_cast<size_t>(mf.param("b"))] = 0.004, truth[static_cast<size_t>(mf.param("cf"))] = 0.02;
  const FitLog log = simulate_log(mf, truth, {20, 200, 0.3, 4096, 0, 4});
  const omnigen::FitResult with = omnigen::fit_parameters(mf, {log}, {"m0", "J0", "Ja", "b", "cf"}, mf.default_params);
  const omnigen::FitResult without = omnigen::fit_parameters(m0, {log}, {"m0", "J0", "Ja"}, m0.default_params);
  CHECK(with.converged);
  const double q = 2 * M_PI / 4096 / std::sqrt(12.0);  // quantisation noise of an angle
  for (const auto& entry : with.residual_rms) {
    const std::string name = entry.first;  // not a structured binding: INFO captures it, which clang 14 refuses
    const double rms = entry.second;
    INFO(name, " rms with friction ", rms, " without ", without.residual_rms.at(name));
    CHECK(rms < 1.5 * q);                               // fits to the encoder resolution
    CHECK(without.residual_rms.at(name) > 20 * q);      // the misfit the report shows
  }
  CHECK(std::abs(with.estimate[3] / 0.004 - 1) < 0.02);
  CHECK(std::abs(with.estimate[4] / 0.02 - 1) < 0.02);
}

TEST_CASE("glitches in the logged angles: the robust fit despikes, down-weights and keeps the truth inside 3 sigma") {
  const AnyModel m = omnigen::any_model(omnigen::models::kiwi3::table);
  std::vector<double> truth = m.default_params;
  truth[0] *= 1.2, truth[1] *= 0.85, truth[3] *= 1.25;  // m0, J0, Ja
  FitLog log = simulate_log(m, truth, {20, 200, 0.3, 4096, 0.01, 3});
  int spikes = 0;  // a 0.3 rad glitch (~200 encoder counts) on ~1 % of the samples of every wheel
  for (const char* w : {"angle_w1", "angle_w2", "angle_w3"}) {
    auto& a = log.columns.at(w);
    for (size_t j = 50; j < a.size(); j += 97) a[j] += 0.3, ++spikes;
  }
  // Differentiated twice, a glitch ruins the equation-error start (m0 ~0.7 for 2.88); despiked, the start is
  // as good as from the clean log (~13 % low at 200 Hz on this fast motion; the output error refines it).
  const omnigen::EquationErrorResult plain = omnigen::equation_error(m, {log}, {0, 1, 3}, m.default_params, false);
  const omnigen::EquationErrorResult robust = omnigen::equation_error(m, {log}, {0, 1, 3}, m.default_params, true);
  CHECK(plain.params[0] < 0.5 * truth[0]);
  CHECK(std::abs(robust.params[0] / truth[0] - 1) < 0.15);
  CHECK(robust.despiked >= spikes);
  omnigen::OutputErrorOptions opt;
  opt.huber = 3;
  const std::vector<std::string> free = {"m0", "J0", "Ja"};
  const omnigen::FitResult r = omnigen::fit_parameters(m, {log}, free, m.default_params, opt);
  CHECK(r.converged);
  CHECK(r.outliers >= spikes);
  for (size_t k = 0; k < free.size(); ++k) {
    const double t = truth[static_cast<size_t>(m.param(free[k]))];
    INFO(free[k], " estimate ", r.estimate[k], " +- ", r.std_error[k], " truth ", t);
    CHECK(std::abs(r.estimate[k] / t - 1) < 0.02);
    CHECK(std::abs(r.estimate[k] - t) < 3 * r.std_error[k]);
  }
}
