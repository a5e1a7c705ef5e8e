// Logged signals for identification: a log in DESIGN names (t and columns), and smoothed derivatives by local
// polynomial fits (Savitzky-Golay on uniform sampling; the same least-squares fit on the actual times otherwise).
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace omnigen {

struct FitLog {
  std::string file;
  std::vector<double> t;                               // s, strictly increasing
  std::map<std::string, std::vector<double>> columns;  // DESIGN names (tau_fl, angle_fl, x, phi, omega, ...)
  bool has(const std::string& n) const { return columns.count(n) != 0; }
  const std::vector<double>& at(const std::string& n) const { return columns.at(n); }
  size_t size() const { return t.size(); }
};

// Half-width (samples) of the smoothing window: 50 ms each side, at least 3 samples (a cubic needs 7 points).
inline int smoothing_half_width(const std::vector<double>& t) {
  if (t.size() < 2) return 3;
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  return std::max(3, static_cast<int>(std::lround(0.05 / dt)));
}

// Value, first and second derivative of y at every sample from a cubic least-squares fit over the window
// [k - half, k + half] (clamped at the ends). Uniform sampling (within 1e-6 relative) uses fixed
// Savitzky-Golay weights for the interior.
struct Smoothed {
  std::vector<double> value, d1, d2;
};

inline Smoothed smooth_derivatives(const std::vector<double>& t, const std::vector<double>& y, int half, int order = 3) {
  const int n = static_cast<int>(t.size());
  Smoothed s{std::vector<double>(static_cast<size_t>(n)), std::vector<double>(static_cast<size_t>(n)),
             std::vector<double>(static_cast<size_t>(n))};
  if (n < 2 * half + 1) throw std::invalid_argument("too few samples for the smoothing window");
  const double dt = (t.back() - t.front()) / (n - 1);
  bool uniform = true;
  for (int k = 1; k < n && uniform; ++k) uniform = std::abs(t[static_cast<size_t>(k)] - t[static_cast<size_t>(k - 1)] - dt) <= 1e-6 * dt;
  // Rows of the pseudo-inverse of the Vandermonde matrix at offsets (t_j - t_c) / scale give the derivatives.
  auto weights = [&](int lo, int hi, int c) {
    const double scale = dt * half;
    Eigen::MatrixXd V(hi - lo + 1, order + 1);
    for (int j = lo; j <= hi; ++j) {
      const double x = (t[static_cast<size_t>(j)] - t[static_cast<size_t>(c)]) / scale;
      double pw = 1;
      for (int q = 0; q <= order; ++q, pw *= x) V(j - lo, q) = pw;
    }
    Eigen::MatrixXd W = (V.transpose() * V).ldlt().solve(V.transpose());  // (order+1) x window
    W.row(1) /= scale;
    W.row(2) *= 2 / (scale * scale);
    return W;
  };
  auto apply = [&](const Eigen::MatrixXd& W, int lo, int k) {
    double a = 0, b = 0, c = 0;
    for (int j = 0; j < W.cols(); ++j) {
      const double v = y[static_cast<size_t>(lo + j)];
      a += W(0, j) * v, b += W(1, j) * v, c += W(2, j) * v;
    }
    s.value[static_cast<size_t>(k)] = a, s.d1[static_cast<size_t>(k)] = b, s.d2[static_cast<size_t>(k)] = c;
  };
  Eigen::MatrixXd Wmid;
  if (uniform) Wmid = weights(0, 2 * half, half);
  for (int k = 0; k < n; ++k) {
    const int lo = std::clamp(k - half, 0, n - 1 - 2 * half), hi = lo + 2 * half;
    if (uniform && lo == k - half) apply(Wmid, lo, k);
    else apply(weights(lo, hi, k), lo, k);
  }
  return s;
}

}  // namespace omnigen
