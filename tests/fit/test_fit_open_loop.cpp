// Open-loop validation and missing samples (runtime/omnigen/fit.hpp: open_loop, trace_fit, FitLog::missing):
// the figures on a hand-worked trace; a kiwi3 log simulated here from known parameters is predicted open loop
// from its first sample by the true parameters (R^2 ~ 1, NRMSE fit ~ 100) and clearly worse by wrong ones; a
// block of zeroed angle samples marked missing is skipped by the validation and by the fit (which then finds the
// truth again), while the same zeros unmarked spoil both.
#include "omnigen/fit.hpp"
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "kiwi3.hpp"
#include "support/synthetic_log.hpp"

using omnigen::FitLog;
using omnigen::AnyModel;
using omnigen::test::simulate_log;

namespace {

// angle_w1 set to 0 on rows [from, to), marked missing if `mark`.
FitLog with_dead_block(FitLog log, size_t from, size_t to, bool mark) {
  std::vector<char> miss(log.size(), 0);
  for (size_t j = from; j < to; ++j) log.columns["angle_w1"][j] = 0, miss[j] = 1;
  if (mark) log.missing["angle_w1"] = miss;
  return log;
}

}  // namespace

TEST_CASE("trace_fit: RMS, NRMSE fit and R^2 worked out by hand, missing samples left out") {
  omnigen::FitTrace tr;
  tr.signals = {"phi"};
  tr.t = {0, 1, 2, 3};
  tr.rows = {0, 1, 2, 3};
  tr.logged = {{1, 2, 3, 100}};
  tr.predicted = {{1, 2, 4, 0}};
  FitLog log;
  log.t = tr.t;
  log.missing["phi"] = {0, 0, 0, 1};  // the last sample has no reading
  const omnigen::SignalFit f = omnigen::trace_fit(tr, log).at("phi");
  // y = 1, 2, 3 (mean 2), yhat = 1, 2, 4: |y - yhat|^2 = 1, |y - mean|^2 = 2.
  CHECK(f.samples == 3);
  CHECK(f.rms == doctest::Approx(std::sqrt(1.0 / 3)));
  CHECK(f.r2 == doctest::Approx(0.5));
  CHECK(f.nrmse_fit == doctest::Approx(100 * (1 - std::sqrt(0.5))));
}

TEST_CASE("open-loop validation on a log simulated from known parameters: truth ~ perfect, wrong parameters clearly less") {
  const AnyModel m = omnigen::any_model(omnigen::models::kiwi3::table);
  const std::vector<double> truth = m.default_params;
  const FitLog log = simulate_log(m, truth, {10, 200, 0.3, 0, 0, 7});
  const omnigen::OutputErrorOptions opt;
  const omnigen::OpenLoop good = omnigen::open_loop(m, log, truth, opt);
  CHECK(!good.diverged);
  REQUIRE(good.signals.size() == 3);  // the three wheel angles
  // The simulation is the same model and integrator family (RK4, 5 substeps against the log's 8); what differs is
  // the start: the velocities from the smoothed log at t0 (a one-sided cubic fit). kiwi3 has no friction, so
  // that small error is never damped and drifts linearly: RMS 0.06-0.13 rad after 10 s, against wheel angles
  // whose spread is ~260 rad: R^2 is 1 to ~1e-7, NRMSE fit ~99.95.
  for (const auto& signal : good.signals) {  // no structured binding: INFO captures it (clang 14 refuses)
    const std::string& name = signal.first;
    const auto& f = signal.second;
    INFO(name << ": R^2 " << f.r2 << ", NRMSE fit " << f.nrmse_fit << ", RMS " << f.rms);
    CHECK(f.r2 > 1 - 1e-5);
    CHECK(f.nrmse_fit > 99.5);
    CHECK(f.samples == static_cast<int>(log.size()));
  }
  // Wrong parameters: platform mass and yaw inertia doubled, wheel inertia halved.
  std::vector<double> wrong = truth;
  wrong[static_cast<size_t>(m.param("m0"))] *= 2, wrong[static_cast<size_t>(m.param("J0"))] *= 2, wrong[static_cast<size_t>(m.param("Ja"))] *= 0.5;
  const omnigen::OpenLoop bad = omnigen::open_loop(m, log, wrong, opt);
  for (const auto& signal : bad.signals) {
    const std::string& name = signal.first;
    const auto& f = signal.second;
    INFO(name << ": R^2 " << f.r2 << ", NRMSE fit " << f.nrmse_fit);
    CHECK(f.r2 < 0.99);
    CHECK(f.nrmse_fit < 90);
  }
  // A dead block of angle_w1 (rows 400-799 read 0): marked missing, the validation skips it; unmarked, the
  // zeros count as readings and angle_w1's figures collapse.
  const omnigen::OpenLoop marked = omnigen::open_loop(m, with_dead_block(log, 400, 800, true), truth, opt);
  CHECK(marked.signals.at("angle_w1").samples == static_cast<int>(log.size()) - 400);
  CHECK(marked.signals.at("angle_w1").r2 > 1 - 1e-5);
  const omnigen::OpenLoop unmarked = omnigen::open_loop(m, with_dead_block(log, 400, 800, false), truth, opt);
  CHECK(unmarked.signals.at("angle_w1").r2 < 0.9);
}

TEST_CASE("missing samples are skipped by the fit for that signal only: the noise-free truth comes back") {
  const AnyModel m = omnigen::any_model(omnigen::models::kiwi3::table);
  std::vector<double> truth = m.default_params;
  truth[0] *= 1.2, truth[1] *= 0.85, truth[3] *= 1.25;  // m0, J0, Ja
  const std::vector<std::string> free = {"m0", "J0", "Ja"};
  const FitLog log = simulate_log(m, truth, {10, 200, 0.3, 0, 0, 2});
  // Marked: the other wheels' angles and the rest of angle_w1 determine the same parameters, noise-free, so the
  // estimate is the truth to the solver's tolerance (1e-6, as on the clean log).
  const omnigen::FitResult r = omnigen::fit_parameters(m, {with_dead_block(log, 600, 1000, true)}, free, m.default_params);
  CHECK(r.converged);
  for (size_t k = 0; k < free.size(); ++k) {
    INFO(free[k] << " estimate " << r.estimate[k]);
    CHECK(std::abs(r.estimate[k] / truth[static_cast<size_t>(m.param(free[k]))] - 1) < 1e-6);
  }
  // Unmarked, the zeros are fitted as angles: at least one estimate is off by more than 1 %.
  const omnigen::FitResult z = omnigen::fit_parameters(m, {with_dead_block(log, 600, 1000, false)}, free, m.default_params);
  double worst = 0;
  for (size_t k = 0; k < free.size(); ++k) worst = std::max(worst, std::abs(z.estimate[k] / truth[static_cast<size_t>(m.param(free[k]))] - 1));
  CHECK(worst > 0.01);
}
