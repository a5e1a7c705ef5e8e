// Identification benchmark (prints numbers; not a timed test): a 60 s synthetic kiwi3 log at 1 kHz with encoder
// quantisation and 1 % torque noise; wall time of the equation-error fit and of the whole fit (equation error +
// output error with Ceres). Targets (issue 6): < 50 ms and < 2 s. Run: tests/bench/run_fit [build-dir].
#include <chrono>
#include <cstdio>

#include "kiwi3.hpp"
#include "omnigen/fit.hpp"
#include "support/synthetic_log.hpp"

int main() {
  const omnigen::FitModel m = OMNIGEN_FIT_MODEL(kiwi3);
  std::vector<double> truth = m.default_params;
  truth[0] *= 1.2, truth[1] *= 0.85, truth[3] *= 1.25;
  const omnigen::FitLog log = omnigen::test::simulate_log(m, truth, {60, 1000, 0.3, 4096, 0.01, 5});
  const std::vector<int> free = {0, 1, 3};
  using clock = std::chrono::steady_clock;
  double best = 1e300;
  omnigen::EquationErrorResult ee;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = clock::now();
    ee = omnigen::equation_error(m, {log}, free, m.default_params);
    best = std::min(best, std::chrono::duration<double>(clock::now() - t0).count());
  }
  std::printf("60 s log at 1 kHz (%zu samples), kiwi3, free m0, J0, Ja\n", log.size());
  std::printf("equation error: %.1f ms (best of 5); m0 %.4f J0 %.5f Ja %.4e (truth %.4f %.5f %.4e)\n", best * 1e3,
              ee.params[0], ee.params[1], ee.params[3], truth[0], truth[1], truth[3]);
  const auto t0 = clock::now();
  const omnigen::FitReport r = omnigen::fit_parameters(m, {log}, {"m0", "J0", "Ja"}, m.default_params);
  const double t_all = std::chrono::duration<double>(clock::now() - t0).count();
  std::printf("equation + output error: %.2f s, %d iterations, %s; m0 %.4f +- %.4f, J0 %.5f +- %.5f, Ja %.4e +- %.1e\n",
              t_all, r.iterations, r.converged ? "converged" : "NOT converged", r.estimate[0], r.std_error[0],
              r.estimate[1], r.std_error[1], r.estimate[2], r.std_error[2]);
  return 0;
}
