// Identification benchmark (prints numbers; not a timed test): a 60 s synthetic kiwi3 log at 1 kHz with encoder
// quantisation and 1 % torque noise; wall time of the equation-error fit and of the whole fit (equation error +
// output error with Ceres). Targets (issue 6): < 50 ms and < 2 s. Run: tests/bench/run_fit [build-dir].
#include <chrono>
#include <cstdio>

#include "kiwi3.hpp"
#include "omnigen/fit.hpp"
#include "support/synthetic_log.hpp"

int main() {
  const omnigen::AnyModel m = omnigen::any_model(omnigen::models::kiwi3::table);
  std::vector<double> truth = m.default_params;
  truth[0] *= 1.2, truth[1] *= 0.85, truth[3] *= 1.25;
  // Torque amplitude 0.3 N m: an aggressive run (the platform spins up to 62 rad/s, 10 m/s).
  const std::vector<omnigen::FitLog> logs = {omnigen::test::simulate_log(m, truth, {60, 1000, 0.3, 4096, 0.01, 5})};
  const omnigen::FitLog& log = logs[0];
  const std::vector<int> free = {0, 1, 3};
  using clock = std::chrono::steady_clock;
  double best = 1e300;
  omnigen::EquationErrorResult ee;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = clock::now();
    ee = omnigen::equation_error(m, logs, free, m.default_params);
    best = std::min(best, std::chrono::duration<double>(clock::now() - t0).count());
  }
  std::printf("60 s log at 1 kHz (%zu samples), kiwi3, free m0, J0, Ja\n", log.size());
  std::printf("equation error: %.1f ms (best of 5); m0 %.4f J0 %.5f Ja %.4e (truth %.4f %.5f %.4e)\n", best * 1e3,
              ee.params[0], ee.params[1], ee.params[3], truth[0], truth[1], truth[3]);
  const auto t0 = clock::now();
  const omnigen::FitResult r = omnigen::fit_parameters(m, logs, {"m0", "J0", "Ja"}, m.default_params);
  const double t_all = std::chrono::duration<double>(clock::now() - t0).count();
  std::printf("equation + output error: %.2f s, %d iterations, %s; m0 %.4f +- %.4f, J0 %.5f +- %.5f, Ja %.4e +- %.1e\n",
              t_all, r.iterations, r.converged ? "converged" : "NOT converged", r.estimate[0], r.std_error[0],
              r.estimate[1], r.std_error[1], r.estimate[2], r.std_error[2]);
  // A moderate run (0.02 N m: up to 0.7 m/s and 4 rad/s), as a robot would log it.
  const std::vector<omnigen::FitLog> slow = {omnigen::test::simulate_log(m, truth, {60, 1000, 0.02, 4096, 0.01, 5})};
  best = 1e300;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t1 = clock::now();
    ee = omnigen::equation_error(m, slow, free, m.default_params);
    best = std::min(best, std::chrono::duration<double>(clock::now() - t1).count());
  }
  std::printf("moderate run: equation error %.1f ms; m0 %.4f J0 %.5f Ja %.4e\n", best * 1e3, ee.params[0], ee.params[1], ee.params[3]);
  const auto t2 = clock::now();
  const omnigen::FitResult rs = omnigen::fit_parameters(m, slow, {"m0", "J0", "Ja"}, m.default_params);
  std::printf("moderate run: equation + output error %.2f s, %d iterations; m0 %.5f +- %.1e, J0 %.6f +- %.1e, Ja %.5e +- %.1e\n",
              std::chrono::duration<double>(clock::now() - t2).count(), rs.iterations, rs.estimate[0], rs.std_error[0],
              rs.estimate[1], rs.std_error[1], rs.estimate[2], rs.std_error[2]);
  return 0;
}
