// Synthetic logs for identification tests and benchmarks: a model simulated from rest under smooth multi-sine
// inputs (linear between samples, as the fit assumes), RK4 with 8 substeps per sample; t, inputs, wheel angles
// (optionally quantised like an encoder) and input noise.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "omnigen/any_model.hpp"
#include "omnigen/fit_signals.hpp"

namespace omnigen::test {

struct LogOptions {
  double seconds = 20, rate_hz = 200, torque = 0.3;
  double encoder_counts = 0;  // per revolution; 0 = exact angles
  double input_noise = 0;     // relative (of the input amplitude)
  unsigned seed = 1;
};

// Simulates the model from rest with smooth multi-sine torques (linear between samples, as the fit assumes) by
// RK4 with 8 substeps per sample; logs t, the inputs and the wheel angles.
inline omnigen::FitLog simulate_log(const omnigen::AnyModel& m, const std::vector<double>& p, const LogOptions& o) {
  std::vector<double> c(static_cast<size_t>(m.nc) + 1);
  m.prepare(p.data(), c.data());
  const int n = static_cast<int>(o.seconds * o.rate_hz) + 1, nx = m.nx, nw = m.nw, nu = m.nu;
  const double dt = 1 / o.rate_hz;
  omnigen::FitLog log;
  log.file = "synthetic.csv";
  std::vector<std::vector<double>> U(static_cast<size_t>(nu), std::vector<double>(static_cast<size_t>(n)));
  for (int i = 0; i < nu; ++i)
    for (int k = 0; k < n; ++k) {
      const double t = k * dt;
      U[static_cast<size_t>(i)][static_cast<size_t>(k)] =
          o.torque * (std::sin(2 * M_PI * (0.31 + 0.17 * i) * t + i) + 0.6 * std::sin(2 * M_PI * (0.93 + 0.11 * i) * t + 2 * i) +
                      0.4 * std::cos(2 * M_PI * (1.7 - 0.2 * i) * t));
    }
  std::vector<double> X(static_cast<size_t>(nx + nw), 0.0), f(static_cast<size_t>(nx)), r(static_cast<size_t>(nw)), u(static_cast<size_t>(nu));
  auto deriv = [&](const std::vector<double>& s, double t, std::vector<double>& d) {
    const double kk = std::min(t / dt, n - 1.000001);
    const int k = static_cast<int>(kk);
    const double a = kk - k;
    for (int i = 0; i < nu; ++i) u[static_cast<size_t>(i)] = (1 - a) * U[static_cast<size_t>(i)][static_cast<size_t>(k)] + a * U[static_cast<size_t>(i)][static_cast<size_t>(k + 1)];
    m.rhs(s.data(), u.data(), c.data(), f.data());
    m.wheel_rates(s.data(), c.data(), r.data());
    d.assign(s.size(), 0);
    for (int i = 0; i < nx; ++i) d[static_cast<size_t>(i)] = f[static_cast<size_t>(i)];
    for (int i = 0; i < nw; ++i) d[static_cast<size_t>(nx + i)] = r[static_cast<size_t>(i)];
  };
  std::vector<std::vector<double>> angles(static_cast<size_t>(nw));
  std::vector<double> k1, k2, k3, k4, tmp(X.size());
  const int sub = 8;
  for (int k = 0; k < n; ++k) {
    log.t.push_back(k * dt);
    for (int i = 0; i < nw; ++i) angles[static_cast<size_t>(i)].push_back(X[static_cast<size_t>(nx + i)]);
    if (k == n - 1) break;
    const double h = dt / sub;
    for (int q = 0; q < sub; ++q) {
      const double t = k * dt + q * h;
      deriv(X, t, k1);
      for (size_t j = 0; j < X.size(); ++j) tmp[j] = X[j] + h / 2 * k1[j];
      deriv(tmp, t + h / 2, k2);
      for (size_t j = 0; j < X.size(); ++j) tmp[j] = X[j] + h / 2 * k2[j];
      deriv(tmp, t + h / 2, k3);
      for (size_t j = 0; j < X.size(); ++j) tmp[j] = X[j] + h * k3[j];
      deriv(tmp, t + h, k4);
      for (size_t j = 0; j < X.size(); ++j) X[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
  }
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> N01(0, 1);
  for (int i = 0; i < nw; ++i) {
    auto a = angles[static_cast<size_t>(i)];
    if (o.encoder_counts > 0) {
      const double q = 2 * M_PI / o.encoder_counts;
      for (auto& v : a) v = q * std::floor(v / q);
    }
    log.columns["angle_" + m.wheel_names[static_cast<size_t>(i)]] = a;
  }
  for (int i = 0; i < nu; ++i) {
    auto col = U[static_cast<size_t>(i)];
    for (auto& v : col) v += o.input_noise * o.torque * N01(rng);
    log.columns[m.input_names[static_cast<size_t>(i)]] = col;
  }
  return log;
}

}  // namespace omnigen::test
