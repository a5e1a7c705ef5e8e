// Simulation of an AnyModel: inputs as a function of time (constants, a CSV series, a controller), the states at
// the requested times, and an observer called at each of them with everything the model can say there.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "omnigen/any_model.hpp"
#include "omnigen/integrate.hpp"
#include "omnigen/rosenbrock.hpp"

namespace omnigen {

using InputFn = std::function<void(double t, const double* x, double* u)>;  // u[nu] at (t, x)

enum class Method { dopri5, rk4, ros2 };

// Called at every output time with the state and the input applied there.
using Observer = std::function<void(double t, const double* x, const double* u)>;

struct SimulateOptions {
  Method method = Method::dopri5;
  double rtol = 1e-10;             // dopri5 and ros2 (atol = rtol)
  std::vector<double> breakpoints;  // times where the input jumps or kinks: the adaptive methods restart there
  Observer observer;                // optional
};

namespace detail {

inline std::vector<Vec> integrate_segment(const AnyModel& m, const std::vector<double>& c, const InputFn& input,
                                          const SimulateOptions& opt, const Vec& x0, const std::vector<double>& times) {
  std::vector<double> u(static_cast<size_t>(m.nu));
  const Rhs f = [&](double t, const Vec& x, Vec& xdot) {
    xdot.resize(m.nx);
    input(t, x.data(), u.data());
    m.rhs(x.data(), u.data(), c.data(), xdot.data());
  };
  if (opt.method == Method::rk4) {  // one step per output interval
    std::vector<Vec> xs = {x0};
    for (size_t k = 1; k < times.size(); ++k) xs.push_back(rk4(f, times[k - 1], xs.back(), times[k] - times[k - 1], 1));
    return xs;
  }
  if (opt.method == Method::ros2) {
    std::vector<double> Jr(static_cast<size_t>(m.nx * m.nx));
    const Jacobian jac = [&](double t, const Vec& x, Eigen::MatrixXd& J) {
      // d xdot / dx at fixed input: the generated Jacobian (row-major).
      input(t, x.data(), u.data());
      m.jac_x(x.data(), u.data(), c.data(), Jr.data());
      for (int i = 0; i < m.nx; ++i)
        for (int j = 0; j < m.nx; ++j) J(i, j) = Jr[static_cast<size_t>(i * m.nx + j)];
    };
    Ros2Options o;
    o.rtol = o.atol = opt.rtol;
    return ros2(f, jac, times.front(), x0, times, o);
  }
  Dopri5Options o;
  o.rtol = opt.rtol;
  o.atol = Vec::Constant(m.nx, opt.rtol);
  return dopri5(f, times.front(), x0, times, o);
}

inline std::vector<Vec> simulate_states(const AnyModel& m, const std::vector<double>& c, const InputFn& input,
                                        const Vec& x0, const std::vector<double>& times, const SimulateOptions& opt) {
  std::vector<double> breaks;
  for (double b : opt.breakpoints)
    if (b > times.front() && b < times.back()) breaks.push_back(b);
  if (breaks.empty() || opt.method == Method::rk4) return detail::integrate_segment(m, c, input, opt, x0, times);
  breaks.push_back(times.back());
  std::vector<Vec> xs = {x0};
  Vec x = x0;
  double t0 = times.front();
  size_t next = 1;
  for (double b : breaks) {
    std::vector<double> seg = {t0};
    while (next < times.size() && times[next] < b) seg.push_back(times[next++]);
    seg.push_back(b);
    const auto part = detail::integrate_segment(m, c, input, opt, x, seg);
    for (size_t k = 1; k + 1 < part.size(); ++k) xs.push_back(part[k]);
    x = part.back();
    if (next < times.size() && times[next] == b) xs.push_back(x), ++next;
    t0 = b;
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
