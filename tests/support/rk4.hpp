// A fixed-step classical Runge-Kutta integrator for tests that compare two formalisms or a closed form: both
// sides use the same method and step, so what differs is the model, not the integrator.
#pragma once

#include <vector>

namespace omnigen::test {

// f(x, xdot) evaluates the derivative; integrates from x over `steps` steps of size h, in place.
template <class F>
void rk4(F f, std::vector<double>& x, double h, long steps) {
  const size_t n = x.size();
  std::vector<double> k1(n), k2(n), k3(n), k4(n), tmp(n);
  for (long s = 0; s < steps; ++s) {
    f(x.data(), k1.data());
    for (size_t i = 0; i < n; ++i) tmp[i] = x[i] + h / 2 * k1[i];
    f(tmp.data(), k2.data());
    for (size_t i = 0; i < n; ++i) tmp[i] = x[i] + h / 2 * k2[i];
    f(tmp.data(), k3.data());
    for (size_t i = 0; i < n; ++i) tmp[i] = x[i] + h * k3[i];
    f(tmp.data(), k4.data());
    for (size_t i = 0; i < n; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
}

}  // namespace omnigen::test
