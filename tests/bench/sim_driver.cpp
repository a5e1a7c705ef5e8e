// Simulation benchmark, our side (driven by tests/bench/run_sim): the 10 s zeidis2019 run of Zeidis Fig. 4
// (torques (102), from rest) with the runtime's DOPRI5 at rtol = atol = 1e-10 and dense output every 1 ms, on the
// committed generated header; then fixed-step RK4 steps per second, through the runtime's rk4 (std::function,
// Eigen vectors) and as a plain loop on arrays calling the generated rhs directly.
// Prints "key value" lines; the final states are printed in full precision for the cross-check with scipy.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "omnigen/integrate.hpp"
#include "omnigen/model.hpp"
#include "zeidis2019.hpp"

namespace {
using zeidis2019_model = omnigen::models::zeidis2019::model;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void print_state(const char* key, const double* x) {
  std::printf("%s", key);
  for (int i = 0; i < 6; ++i) std::printf(" %.17g", x[i]);
  std::printf("\n");
}
}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 5;
  const long rk4_steps = argc > 2 ? std::atol(argv[2]) : 1000000;
  const omnigen::Prepared<zeidis2019_model> m;
  const double u[4] = {0.05, 0.25, -0.05, 0.2};
  std::vector<double> times(10001);
  for (size_t i = 0; i < times.size(); ++i) times[i] = 1e-3 * static_cast<double>(i);

  // DOPRI5 with dense output: the whole simulation, including storing the 10001 output states.
  const omnigen::Rhs f = [&](double, const omnigen::Vec& x, omnigen::Vec& xdot) {
    xdot.resize(6);
    m.rhs(x.data(), u, xdot.data());
  };
  omnigen::Dopri5Options opt;
  opt.rtol = 1e-10;
  opt.atol = omnigen::Vec::Constant(6, 1e-10);
  std::vector<double> wall;
  omnigen::Dopri5Stats st;
  std::vector<omnigen::Vec> xs;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    xs = omnigen::dopri5(f, 0, omnigen::Vec::Zero(6), times, opt, &st);
    wall.push_back(seconds_since(t0));
  }
  std::printf("dopri5_wall_min_s %.6g\ndopri5_wall_median_s %.6g\n", *std::min_element(wall.begin(), wall.end()), median(wall));
  std::printf("dopri5_steps %ld\ndopri5_rejected %ld\ndopri5_evaluations %ld\ndopri5_outputs %zu\n", st.steps, st.rejected,
              st.evaluations, xs.size());
  print_state("dopri5_final", xs.back().data());

  // RK4, h = 1e-5 over rk4_steps steps (10 s at the default): the runtime's rk4 ...
  const double h = 10.0 / static_cast<double>(rk4_steps);
  wall.clear();
  omnigen::Vec xr;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    xr = omnigen::rk4(f, 0, omnigen::Vec::Zero(6), h, rk4_steps);
    wall.push_back(seconds_since(t0));
  }
  std::printf("rk4_runtime_steps %ld\nrk4_runtime_steps_per_s %.6g\n", rk4_steps,
              static_cast<double>(rk4_steps) / *std::min_element(wall.begin(), wall.end()));
  print_state("rk4_runtime_final", xr.data());

  // ... and a plain loop on arrays with the generated rhs (what firmware would write).
  wall.clear();
  double x[6];
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    double k1[6], k2[6], k3[6], k4[6], tmp[6];
    std::fill(x, x + 6, 0.0);
    for (long s = 0; s < rk4_steps; ++s) {
      m.rhs(x, u, k1);
      for (int i = 0; i < 6; ++i) tmp[i] = x[i] + h / 2 * k1[i];
      m.rhs(tmp, u, k2);
      for (int i = 0; i < 6; ++i) tmp[i] = x[i] + h / 2 * k2[i];
      m.rhs(tmp, u, k3);
      for (int i = 0; i < 6; ++i) tmp[i] = x[i] + h * k3[i];
      m.rhs(tmp, u, k4);
      for (int i = 0; i < 6; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    wall.push_back(seconds_since(t0));
  }
  std::printf("rk4_plain_steps_per_s %.6g\n", static_cast<double>(rk4_steps) / *std::min_element(wall.begin(), wall.end()));
  print_state("rk4_plain_final", x);
  return 0;
}
