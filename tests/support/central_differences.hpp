// Central differences of a vector function, for checking generated Jacobians in tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

// Central differences of f: R^n -> R^m at x (step h relative), row-major m x n. f(x, out) writes m values.
template <class F>
std::vector<double> central(F f, std::vector<double> x, int m, double h) {
  const int n = static_cast<int>(x.size());
  std::vector<double> J(static_cast<size_t>(m * n)), fp(static_cast<size_t>(m)), fm(static_cast<size_t>(m));
  for (int j = 0; j < n; ++j) {
    const double x0 = x[static_cast<size_t>(j)], d = h * std::max(1.0, std::abs(x0));
    x[static_cast<size_t>(j)] = x0 + d;
    f(x, fp);
    x[static_cast<size_t>(j)] = x0 - d;
    f(x, fm);
    x[static_cast<size_t>(j)] = x0;
    for (int i = 0; i < m; ++i) J[static_cast<size_t>(i * n + j)] = (fp[static_cast<size_t>(i)] - fm[static_cast<size_t>(i)]) / (2 * d);
  }
  return J;
}
