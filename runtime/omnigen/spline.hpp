// Cubic smoothing spline (Reinsch; Green & Silverman, "Nonparametric Regression and GLMs", Sec. 2.3): the f that
// minimises sum (y_i - f(t_i))^2 + alpha * integral f''^2, a natural cubic spline with knots at the samples. It
// has continuous acceleration (C2), so poses logged or planned as samples give smooth velocities and
// accelerations; alpha = 0 interpolates. Natural ends: f'' = 0 at the first and last sample.
#pragma once

#include <Eigen/Sparse>
#include <algorithm>
#include <stdexcept>
#include <vector>

namespace omnigen {

class SmoothingSpline {
 public:
  SmoothingSpline(std::vector<double> t, const std::vector<double>& y, double alpha) : t_(std::move(t)) {
    const std::size_t n = t_.size();
    if (n < 3 || y.size() != n) throw std::invalid_argument("SmoothingSpline: expected at least 3 samples");
    std::vector<double> h(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) h[i] = t_[i + 1] - t_[i];
    // Q (n x n-2) and R (n-2 x n-2); unknowns gamma = f'' at the interior knots.
    const auto m = static_cast<Eigen::Index>(n - 2);
    Eigen::SparseMatrix<double> Q(static_cast<Eigen::Index>(n), m), R(m, m);
    std::vector<Eigen::Triplet<double>> q, r;
    for (std::size_t j = 1; j + 1 < n; ++j) {
      const auto c = static_cast<Eigen::Index>(j - 1);
      q.emplace_back(static_cast<Eigen::Index>(j - 1), c, 1 / h[j - 1]);
      q.emplace_back(static_cast<Eigen::Index>(j), c, -1 / h[j - 1] - 1 / h[j]);
      q.emplace_back(static_cast<Eigen::Index>(j + 1), c, 1 / h[j]);
      r.emplace_back(c, c, (h[j - 1] + h[j]) / 3);
      if (j + 2 < n) r.emplace_back(c, c + 1, h[j] / 6), r.emplace_back(c + 1, c, h[j] / 6);
    }
    Q.setFromTriplets(q.begin(), q.end());
    R.setFromTriplets(r.begin(), r.end());
    const Eigen::Map<const Eigen::VectorXd> Y(y.data(), static_cast<Eigen::Index>(n));
    const Eigen::SparseMatrix<double> A = R + alpha * Eigen::SparseMatrix<double>(Q.transpose() * Q);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);  // symmetric positive definite, banded
    if (solver.info() != Eigen::Success) throw std::runtime_error("SmoothingSpline: singular system");
    const Eigen::VectorXd gamma = solver.solve(Q.transpose() * Y);
    const Eigen::VectorXd g = Y - alpha * (Q * gamma);
    // Per-interval cubic coefficients: f = a + b s + c s^2 + d s^3 with s = t - t_i.
    a_.resize(n - 1), b_.resize(n - 1), c_.resize(n - 1), d_.resize(n - 1);
    auto second = [&](std::size_t i) { return i == 0 || i + 1 == n ? 0.0 : gamma(static_cast<Eigen::Index>(i - 1)); };
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double g0 = g(static_cast<Eigen::Index>(i)), g1 = g(static_cast<Eigen::Index>(i + 1));
      const double s0 = second(i), s1 = second(i + 1);
      a_[i] = g0;
      b_[i] = (g1 - g0) / h[i] - h[i] * (2 * s0 + s1) / 6;
      c_[i] = s0 / 2;
      d_[i] = (s1 - s0) / (6 * h[i]);
    }
  }

  // f, f', f'' at t (the end cubics continue outside the samples).
  void eval(double t, double& f, double& df, double& ddf) const {
    const auto k = std::upper_bound(t_.begin(), t_.end(), t) - t_.begin();
    const std::size_t i = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(k - 1, 0, static_cast<std::ptrdiff_t>(a_.size()) - 1));
    const double s = t - t_[i];
    f = a_[i] + s * (b_[i] + s * (c_[i] + s * d_[i]));
    df = b_[i] + s * (2 * c_[i] + 3 * s * d_[i]);
    ddf = 2 * c_[i] + 6 * s * d_[i];
  }

 private:
  std::vector<double> t_, a_, b_, c_, d_;
};

}  // namespace omnigen
