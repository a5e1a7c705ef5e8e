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
  // Samples without a reading (the mapping's missing_when rules): missing[name][row] != 0. The fit and the
  // validation skip them for that signal only. A signal without an entry has no missing sample.
  std::map<std::string, std::vector<char>> missing;
  int dropped_rows = 0;  // rows dropped for a time not above the last kept one (non_increasing_times: drop)
  bool has(const std::string& n) const { return columns.count(n) != 0; }
  bool is_missing(const std::string& n, size_t row) const {
    const auto it = missing.find(n);
    return it != missing.end() && it->second[row] != 0;
  }
  int missing_count(const std::string& n) const {
    const auto it = missing.find(n);
    return it == missing.end() ? 0 : static_cast<int>(std::count(it->second.begin(), it->second.end(), 1));
  }
  const std::vector<double>& at(const std::string& n) const { return columns.at(n); }
  size_t size() const { return t.size(); }
};

// Longest half-width (samples) of the smoothing window: 50 ms each side, at least 3 samples (a cubic needs 7
// points). choose_half_width() picks the window actually used, at most this long.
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

// The smoothing window for a set of signals, from the sampling rate and from the signals themselves: the widest
// half-width h <= smoothing_half_width(t) whose fit residual is still noise, not model error. The residual of
// a cubic fit at the window's centre has variance sigma^2 (1 - w_h) for white noise (w_h the centre weight of
// the smoother), so sigma^2 is estimated from the narrowest window (h = 3) and a window is accepted while its
// mean square residual stays within 1.5 sigma^2 (1 - w_h): bias below ~0.7 sigma. A log of a fast motion
// (a platform spinning at 9 Hz sampled at 1 kHz) gets a few milliseconds, a slow noisy one the full 50 ms; a
// fixed 50 ms window would differentiate the fast one into nonsense. Evaluated on at most ~2000 centres.
inline int choose_half_width(const std::vector<double>& t, const std::vector<const std::vector<double>*>& signals) {
  const int n = static_cast<int>(t.size()), hmax = smoothing_half_width(t);
  if (n < 2 * hmax + 1 || hmax <= 3) return hmax;
  const double dt = (t.back() - t.front()) / (n - 1);
  bool uniform = true;
  for (int k = 1; k < n && uniform; ++k) uniform = std::abs(t[static_cast<size_t>(k)] - t[static_cast<size_t>(k - 1)] - dt) <= 1e-6 * dt;
  auto centre_weights = [&](int h, int k) {  // value row of the cubic fit on [k - h, k + h]
    Eigen::MatrixXd V(2 * h + 1, 4);
    const double scale = t[static_cast<size_t>(k + h)] - t[static_cast<size_t>(k)];
    for (int j = -h; j <= h; ++j) {
      const double x = (t[static_cast<size_t>(k + j)] - t[static_cast<size_t>(k)]) / scale;
      V.row(j + h) << 1, x, x * x, x * x * x;
    }
    return Eigen::VectorXd((V.transpose() * V).ldlt().solve(V.transpose()).row(0).transpose());
  };
  auto residual = [&](int h, const std::vector<double>& y, double& centre_weight) {
    const int step = std::max(1, (n - 2 * h) / 2000);
    double ss = 0, wsum = 0;
    int count = 0;
    Eigen::VectorXd w;
    if (uniform) w = centre_weights(h, h);
    for (int k = h; k + h < n; k += step, ++count) {
      if (!uniform) w = centre_weights(h, k);
      double fit = 0;
      for (int j = -h; j <= h; ++j) fit += w(j + h) * y[static_cast<size_t>(k + j)];
      ss += std::pow(y[static_cast<size_t>(k)] - fit, 2);
      wsum += w(h);
    }
    centre_weight = wsum / count;
    return ss / count;
  };
  int best = hmax;
  for (const auto* y : signals) {
    double w3 = 0;
    const double sigma2 = residual(3, *y, w3) / (1 - w3);
    int h = 3;
    for (int cand = 4; cand <= hmax; cand = std::max(cand + 1, cand * 5 / 4)) {
      double w = 0;
      if (residual(cand, *y, w) > 1.5 * sigma2 * (1 - w)) break;
      h = cand;
    }
    best = std::min(best, h);
  }
  return best;
}

// Spikes (a glitch of an encoder, a dropped reading) removed: samples farther than `k` robust sigmas (median
// absolute deviation x 1.4826 of the deviations) from a local cubic fit of half-width `half` are replaced by
// that fit, in two rounds (a spike pulls its own fit and its neighbours' too; the second round, on the
// repaired signal, catches what the first scale hid). A test on neighbour interpolation (y_j against
// (y_j-1 + y_j+1) / 2) was tried and rejected: on quantised angles its MAD is often 0. Returns the number of
// samples replaced.
inline int despike(const std::vector<double>& t, std::vector<double>& y, int half, double k = 5) {
  int replaced = 0;
  for (int round = 0; round < 2; ++round) {
    const Smoothed s = smooth_derivatives(t, y, half);
    std::vector<double> dev(y.size());
    for (size_t j = 0; j < y.size(); ++j) dev[j] = std::abs(y[j] - s.value[j]);
    std::vector<double> sorted = dev;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double scale = 1.4826 * sorted[sorted.size() / 2];
    if (!(scale > 0)) break;
    for (size_t j = 0; j < y.size(); ++j)
      if (dev[j] > k * scale) y[j] = s.value[j], ++replaced;
  }
  return replaced;
}

}  // namespace omnigen
