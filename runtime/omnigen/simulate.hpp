// Simulation of an AnyModel: inputs as a function of time (constants, a CSV series, a controller), the states at
// the requested times, and an observer called at each of them with everything the model can say there.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "omnigen/any_model.hpp"
#include "omnigen/integrate.hpp"
#include "omnigen/rosenbrock.hpp"

namespace omnigen {

using InputFn = std::function<void(double t, const double* x, double* u)>;  // u[nu] at (t, x)

// Called at every output time with the state and the input applied there.
using Observer = std::function<void(double t, const double* x, const double* u)>;

enum class Method { dopri5, rk4, ros2 };

// States integrated alongside the model's own, after them in every state vector (x0, the results, the observer's
// x): e.g. the orientation of a sphere vehicle whose header does not carry it (sphere_motion.hpp). rhs: edot[n]
// from the model state x[nx] and e[n]; jac (ros2): d edot / d (x, e), n x (nx + n), row-major.
struct AlongsideStates {
  int n = 0;
  std::function<void(const double* x, const double* e, double* edot)> rhs;
  std::function<void(const double* x, const double* e, double* J)> jac;
};

struct SimulateOptions {
  Method method = Method::dopri5;
  double rtol = 1e-10;  // dopri5 and ros2 (atol = rtol)
  // Times where the input jumps or kinks. Every method integrates up to each one and restarts there, and inside
  // an interval the input is held from the left, so a jump at t_k acts from t_k on, for every method alike.
  std::vector<double> breakpoints;
  // The wheel angles integrated alongside: the integrated state is (x[nx], angle[nw]), the angles' rates the
  // model's wheel_rates. x0 and the states returned (and seen by the observer) then have nx + nw entries. The
  // model's own state stays as it is; the angles do not act back on it (they are cyclic coordinates).
  bool wheel_angles = false;
  Observer observer;  // optional
  AlongsideStates alongside;  // optional; after the wheel angles
};

// Size of the integrated state under `opt`: x[nx], then the wheel angles [nw] if asked, then `alongside` [n].
inline int angles_size(const AnyModel& m, const SimulateOptions& opt) { return opt.wheel_angles ? m.nw : 0; }
inline int alongside_offset(const AnyModel& m, const SimulateOptions& opt) { return m.nx + angles_size(m, opt); }
inline int integrated_size(const AnyModel& m, const SimulateOptions& opt) { return alongside_offset(m, opt) + opt.alongside.n; }

namespace detail {

// Integrates over [times.front(), times.back()], an interval with no breakpoint inside, with the input seen from
// the left of the interval's end and from `input_from` on (the breakpoint's own time when it was snapped to an
// output time just before it: the jump acts from the interval's start, its first stage included).
inline std::vector<Vec> integrate_segment(const AnyModel& m, const std::vector<double>& c, const InputFn& input,
                                          const SimulateOptions& opt, const Vec& x0, const std::vector<double>& times,
                                          double input_from) {
  std::vector<double> u(static_cast<size_t>(m.nu));
  const double last = std::nextafter(times.back(), times.front());
  const double first = std::min(std::max(times.front(), input_from), last);
  const auto held = [&](double t, const double* x) { input(std::min(std::max(t, first), last), x, u.data()); };
  const AlongsideStates& a = opt.alongside;
  const int n = integrated_size(m, opt), off = alongside_offset(m, opt);
  const Rhs f = [&](double t, const Vec& x, Vec& xdot) {
    xdot.resize(n);
    held(t, x.data());
    m.rhs(x.data(), u.data(), c.data(), xdot.data());
    if (opt.wheel_angles) m.wheel_rates(x.data(), c.data(), xdot.data() + m.nx);
    if (a.n) a.rhs(x.data(), x.data() + off, xdot.data() + off);
  };
  if (opt.method == Method::rk4) {  // one step per output interval
    std::vector<Vec> xs = {x0};
    for (size_t k = 1; k < times.size(); ++k) xs.push_back(rk4(f, times[k - 1], xs.back(), times[k] - times[k - 1], 1));
    return xs;
  }
  if (opt.method == Method::ros2) {
    std::vector<double> Jr(static_cast<size_t>(m.nx * m.nx)), Ja(static_cast<size_t>(a.n * (m.nx + a.n)));
    const Jacobian jac = [&](double t, const Vec& x, Eigen::MatrixXd& J) {
      // d xdot / dx at fixed input: the generated Jacobian (row-major); the model does not see the states alongside.
      held(t, x.data());
      m.jac_x(x.data(), u.data(), c.data(), Jr.data());
      J.setZero();
      for (int i = 0; i < m.nx; ++i)
        for (int j = 0; j < m.nx; ++j) J(i, j) = Jr[static_cast<size_t>(i * m.nx + j)];
      if (opt.wheel_angles) {
        // d rates / d x by central differences: the rates are linear in the velocities, so this is exact to
        // rounding (the angle rows never feed back into the model's state).
        std::vector<double> xp(x.data(), x.data() + m.nx), rp(static_cast<size_t>(m.nw)), rm(static_cast<size_t>(m.nw));
        for (int j = 0; j < m.nx; ++j) {
          const double h = 1e-6 * std::max(1.0, std::abs(x(j))), xj = xp[static_cast<size_t>(j)];
          xp[static_cast<size_t>(j)] = xj + h;
          m.wheel_rates(xp.data(), c.data(), rp.data());
          xp[static_cast<size_t>(j)] = xj - h;
          m.wheel_rates(xp.data(), c.data(), rm.data());
          xp[static_cast<size_t>(j)] = xj;
          for (int i = 0; i < m.nw; ++i) J(m.nx + i, j) = (rp[static_cast<size_t>(i)] - rm[static_cast<size_t>(i)]) / (2 * h);
        }
      }
      if (!a.n) return;
      // a's columns are (x, e); here e sits after the wheel angles, which no alongside state depends on.
      a.jac(x.data(), x.data() + off, Ja.data());
      const int wa = m.nx + a.n;
      for (int i = 0; i < a.n; ++i)
        for (int j = 0; j < wa; ++j) J(off + i, j < m.nx ? j : j + (off - m.nx)) = Ja[static_cast<size_t>(i * wa + j)];
    };
    Ros2Options o;
    o.rtol = o.atol = opt.rtol;
    return ros2(f, jac, times.front(), x0, times, o);
  }
  Dopri5Options o;
  o.rtol = opt.rtol;
  o.atol = Vec::Constant(n, opt.rtol);
  return dopri5(f, times.front(), x0, times, o);
}

// Two times within rounding of each other are the same instant (a sample at 0.3 and an output time at 3 * 0.1).
inline bool same_instant(double a, double c) { return std::abs(a - c) <= 1e-12 * std::max({1.0, std::abs(a), std::abs(c)}); }

// t, or the output time that is the same instant (times increasing).
inline double snapped_to_output(double t, const std::vector<double>& times) {
  const auto it = std::lower_bound(times.begin(), times.end(), t);
  if (it != times.end() && same_instant(*it, t)) return *it;
  if (it != times.begin() && same_instant(*(it - 1), t)) return *(it - 1);
  return t;
}

// A restart of the integration: `at` (a breakpoint, snapped to an output time when within rounding of one) and
// `input_from`, the latest breakpoint snapped there (the input is read from then on).
struct Restart {
  double at, input_from;
};

// The restarts strictly inside (t0, t1), sorted, one per instant; `start`: input_from of the first interval (a
// breakpoint within rounding of t0 acts from t0).
inline std::vector<Restart> clean_breakpoints(const std::vector<double>& b, const std::vector<double>& times, double& start) {
  const double t0 = times.front(), t1 = times.back();
  std::vector<Restart> r;
  for (double t : b) r.push_back({snapped_to_output(t, times), t});
  std::sort(r.begin(), r.end(), [](const Restart& a, const Restart& c) { return a.at < c.at || (a.at == c.at && a.input_from < c.input_from); });
  std::vector<Restart> out;
  start = t0;
  for (const Restart& x : r) {
    if (same_instant(x.at, t0)) start = std::max(start, x.input_from);
    else if (x.at > t0 && x.at < t1 && !same_instant(x.at, t1)) {
      if (!out.empty() && same_instant(out.back().at, x.at)) out.back().input_from = std::max(out.back().input_from, x.input_from);
      else out.push_back(x);
    }
  }
  return out;
}

inline std::vector<Vec> simulate_states(const AnyModel& m, const std::vector<double>& c, const InputFn& input,
                                        const Vec& x0, const std::vector<double>& times, const SimulateOptions& opt) {
  double from = times.front();
  std::vector<Restart> ends = clean_breakpoints(opt.breakpoints, times, from);
  ends.push_back({times.back(), times.back()});
  std::vector<Vec> xs = {x0};
  Vec x = x0;
  double t0 = times.front();
  size_t next = 1;
  for (const Restart& e : ends) {
    const double b = e.at;
    std::vector<double> seg = {t0};
    while (next < times.size() && times[next] < b) seg.push_back(times[next++]);
    seg.push_back(b);
    const auto part = integrate_segment(m, c, input, opt, x, seg, from);
    for (size_t k = 1; k + 1 < part.size(); ++k) xs.push_back(part[k]);
    x = part.back();
    if (next < times.size() && times[next] == b) xs.push_back(x), ++next;
    t0 = b;
    from = e.input_from;
  }
  return xs;
}

}  // namespace detail

// States at `times` (increasing, times[0] the start) from x0; the observer, if any, sees each of them.
inline std::vector<Vec> simulate(const AnyModel& m, const std::vector<double>& c, const InputFn& input, const Vec& x0,
                                 const std::vector<double>& times, const SimulateOptions& opt = {}) {
  std::vector<Vec> xs = detail::simulate_states(m, c, input, x0, times, opt);
  if (opt.observer) {
    std::vector<double> u(static_cast<size_t>(m.nu));
    for (size_t k = 0; k < xs.size(); ++k) {
      input(times[k], xs[k].data(), u.data());
      opt.observer(times[k], xs[k].data(), u.data());
    }
  }
  return xs;
}

}  // namespace omnigen
