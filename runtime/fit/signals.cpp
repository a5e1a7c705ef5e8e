// The measured signals of a log (with their noise scale) and its multiple-shooting segments (internal.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "internal.hpp"

namespace omnigen::fit_detail {

std::vector<char> near_missing(const std::vector<char>* missing, size_t n, int half) {
  std::vector<char> near(n, 0);
  if (!missing) return near;
  for (size_t j = 0; j < n; ++j)
    if ((*missing)[j])
      for (size_t q = j >= static_cast<size_t>(half) ? j - static_cast<size_t>(half) : 0; q < std::min(n, j + static_cast<size_t>(half) + 1); ++q) near[q] = 1;
  return near;
}

size_t first_reading(const FitLog& log, const std::string& name, size_t from, size_t to) {
  for (size_t j = from; j <= to && j < log.size(); ++j)
    if (!log.is_missing(name, j)) return j;
  return from;
}

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::vector<Measured> measured_signals(const AnyModel& m, const FitLog& log) {
  std::vector<Measured> out;
  for (int i = 0; i < m.nw; ++i) {
    const std::string a = "angle_" + m.wheel_names[static_cast<size_t>(i)];
    if (log.has(a)) out.push_back({a, Measured::wheel_angle, i, &log.at(a)});
  }
  for (int i = 0; i < m.nw; ++i) {
    const std::string r = "rate_" + m.wheel_names[static_cast<size_t>(i)];
    if (log.has(r) && !log.has("angle_" + m.wheel_names[static_cast<size_t>(i)])) out.push_back({r, Measured::wheel_rate, i, &log.at(r)});
  }
  for (int s = 0; s < m.nx; ++s) {
    const std::string& name = m.state_names[static_cast<size_t>(s)];
    if (log.has(name)) out.push_back({name, Measured::state, s, &log.at(name)});
  }
  for (auto& ms : out) {
    if (log.missing.count(ms.name)) ms.missing = &log.missing.at(ms.name);
    ms.heading = ms.kind == Measured::state && ms.name == "phi";
  }
  return out;
}

std::vector<Measured> measured_with_noise(const AnyModel& m, const FitLog& log) {
  std::vector<Measured> sg = measured_signals(m, log);
  if (sg.empty()) throw std::invalid_argument("log " + log.file + " has no signal to compare with (wheel angles or rates, pose, body velocities)");
  for (auto& s : sg) {
    const Smoothed sm = smooth_derivatives(log.t, *s.values, choose_half_width(log.t, {s.values}));
    // Missing samples, and the smoothing windows that reach them, do not count.
    const std::vector<char> near = near_missing(s.missing, log.size(), smoothing_half_width(log.t));
    double ss = 0, lo = 1e300, hi = -1e300;
    int used = 0;
    for (size_t j = 0; j < log.size(); ++j) {
      if (near[j]) continue;
      ss += std::pow((*s.values)[j] - sm.value[j], 2), ++used;
      lo = std::min(lo, (*s.values)[j]), hi = std::max(hi, (*s.values)[j]);
    }
    if (used == 0) throw std::invalid_argument("log " + log.file + ": signal '" + s.name + "' has no reading (every sample is marked missing)");
    s.sigma = std::max(std::sqrt(ss / static_cast<double>(used)), 1e-9 * std::max(1e-9, hi - lo));
  }
  return sg;
}

std::vector<LogSegment> log_segments(const AnyModel& m, const FitLog& log, const BodyKinematics& kin, const OutputErrorOptions& opt) {
  const int n = static_cast<int>(log.size()), npose = m.nx - m.nz;
  const double dt = (log.t.back() - log.t.front()) / static_cast<double>(n - 1);
  const int stride = std::max(1, static_cast<int>(std::lround(opt.max_step / dt)));
  const int per_seg = std::max(2, static_cast<int>(std::lround(opt.segment_seconds / dt)));
  std::vector<LogSegment> out;
  for (int first = 0; first + 2 * stride < n; first += per_seg) {
    const int last = std::min(n - 1, first + per_seg);
    LogSegment sg;
    for (int j = first; j <= last; j += stride) sg.samples.push_back(j);
    sg.x0.assign(static_cast<size_t>(m.nx + m.nw), 0.0);
    for (int a = 0; a < m.nz; ++a) sg.x0[static_cast<size_t>(npose + a)] = kin.z[static_cast<size_t>(first)][static_cast<size_t>(a)];
    for (int s = 0; s < npose; ++s) {
      const std::string& name = m.state_names[static_cast<size_t>(s)];
      // The segment's first sample with a reading (a missing reading is no start value).
      if (log.has(name)) sg.x0[static_cast<size_t>(s)] = log.at(name)[first_reading(log, name, static_cast<size_t>(first), static_cast<size_t>(last))];
      else sg.constant.push_back(s);
    }
    for (int i = 0; i < m.nw; ++i) {
      const std::string a = "angle_" + m.wheel_names[static_cast<size_t>(i)];
      if (log.has(a)) sg.x0[static_cast<size_t>(m.nx + i)] = log.at(a)[static_cast<size_t>(first)];
      else sg.constant.push_back(m.nx + i);
    }
    out.push_back(std::move(sg));
  }
  return out;
}

}  // namespace omnigen::fit_detail
