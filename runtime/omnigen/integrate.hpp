// Integrators for xdot = f(t, x): fixed-step classical RK4 (also as a stepper over any state type), and adaptive Dormand-Prince 5(4) with per-component
// rtol/atol, the PI-free standard step controller, dense output (the method's free 4th-order interpolant) and
// output at requested times. A step-size underflow or a non-finite state throws IntegrationError: never a hang.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace omnigen {

using Vec = Eigen::VectorXd;
using Rhs = std::function<void(double t, const Vec& x, Vec& xdot)>;

struct IntegrationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The two ways RK4 combines states, for a State with Eigen-like arithmetic (vectors, matrices). A state type
// without it (a state and its sensitivities, say) provides its own rk4_stage / rk4_update, found by argument-
// dependent lookup.
template <class State>
void rk4_stage(State& y, const State& x, double c, const State& k) {  // y = x + c k
  y = x + c * k;
}
template <class State>
void rk4_update(State& x, double c, const State& k1, const State& k2, const State& k3, const State& k4) {
  x += c * (k1 + 2 * k2 + 2 * k3 + k4);
}

// The classical RK4 step as a stepper over a state type: step(f, t, x, h) advances x from t to t + h, with
// f(t, x, xdot) the derivative. The stages' work space is sized once, from the state given to the constructor.
template <class State>
struct Rk4Stepper {
  explicit Rk4Stepper(const State& shape) : k1(shape), k2(shape), k3(shape), k4(shape), y(shape) {}
  template <class F>
  void step(F&& f, double t, State& x, double h) {
    f(t, x, k1);
    rk4_stage(y, x, h / 2, k1);
    f(t + h / 2, y, k2);
    rk4_stage(y, x, h / 2, k2);
    f(t + h / 2, y, k3);
    rk4_stage(y, x, h, k3);
    f(t + h, y, k4);
    rk4_update(x, h / 6, k1, k2, k3, k4);
  }
  State k1, k2, k3, k4, y;
};

// Fixed-step RK4 from t0 over `steps` steps of size h.
inline Vec rk4(const Rhs& f, double t0, Vec x, double h, long steps) {
  Rk4Stepper<Vec> stepper(x);
  double t = t0;
  for (long s = 0; s < steps; ++s) {
    stepper.step(f, t, x, h);
    t += h;
    if (!x.allFinite()) throw IntegrationError("rk4: non-finite state at t = " + std::to_string(t));
  }
  return x;
}

struct Dopri5Options {
  double rtol = 1e-8;
  Vec atol;                 // per component; empty = rtol for all
  double h0 = 0;            // first step; 0 = chosen from the derivative
  double h_min = 1e-14;     // relative to |t|: below this the step has underflowed
  long max_steps = 10000000;
};

struct Dopri5Stats {
  long steps = 0, rejected = 0, evaluations = 0;
};

// Integrates from (t0, x0) and returns the states at the requested, increasing times (>= t0), computed with the
// dense output between accepted steps.
inline std::vector<Vec> dopri5(const Rhs& f, double t0, const Vec& x0, const std::vector<double>& times,
                               const Dopri5Options& opt = {}, Dopri5Stats* stats = nullptr) {
  // Dormand & Prince (1980) coefficients.
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9,
                   a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729,
                   a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176, a65 = -5103.0 / 18656,
                   a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784, a76 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200, e6 = 22.0 / 525,
                   e7 = -1.0 / 40;
  // Dense output coefficients (Hairer, Norsett, Wanner, Solving ODEs I, continuous extension of DOPRI5).
  constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799, d4 = -10690763975.0 / 1880347072,
                   d5 = 701980252875.0 / 199316789632, d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;
  const Eigen::Index n = x0.size();
  const Vec atol = opt.atol.size() == n ? opt.atol : Vec::Constant(n, opt.rtol);
  Dopri5Stats st;
  std::vector<Vec> out;
  out.reserve(times.size());
  size_t next = 0;
  while (next < times.size() && times[next] <= t0) out.push_back(x0), ++next;
  if (next == times.size()) return out;
  const double t_end = times.back();

  Vec x = x0, k1(n), k2(n), k3(n), k4(n), k5(n), k6(n), k7(n), xn(n), err(n);
  f(t0, x, k1);
  ++st.evaluations;
  auto norm = [&](const Vec& e, const Vec& a, const Vec& b) {
    double s = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double sc = atol(i) + opt.rtol * std::max(std::abs(a(i)), std::abs(b(i)));
      s += (e(i) / sc) * (e(i) / sc);
    }
    return std::sqrt(s / static_cast<double>(n));
  };
  double t = t0;
  double h = opt.h0;
  if (h <= 0) {  // Hairer's starting step, simplified: |x| / |f| scaled, capped by the interval
    const double d0 = norm(x, x, x), d1n = norm(k1, x, x);
    h = (d0 < 1e-5 || d1n < 1e-5) ? 1e-6 : 0.01 * d0 / d1n;
    h = std::min(h, t_end - t0);
  }
  while (next < times.size()) {
    if (st.steps + st.rejected >= opt.max_steps) throw IntegrationError("dopri5: too many steps at t = " + std::to_string(t));
    // Underflow: a step below h_min that is not just the (short) rest of the interval.
    if (h < opt.h_min * std::max(1.0, std::abs(t)) && h < t_end - t)
      throw IntegrationError("dopri5: step size underflow at t = " + std::to_string(t) + " (h = " + std::to_string(h) + ")");
    h = std::min(h, t_end - t);
    f(t + c2 * h, x + h * (a21 * k1), k2);
    f(t + c3 * h, x + h * (a31 * k1 + a32 * k2), k3);
    f(t + c4 * h, x + h * (a41 * k1 + a42 * k2 + a43 * k3), k4);
    f(t + c5 * h, x + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4), k5);
    f(t + h, x + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5), k6);
    xn = x + h * (a71 * k1 + a73 * k3 + a74 * k4 + a75 * k5 + a76 * k6);
    f(t + h, xn, k7);
    st.evaluations += 6;
    err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    const double e = norm(err, x, xn);
    if (!std::isfinite(e) || !xn.allFinite()) {
      if (h <= opt.h_min * std::max(1.0, std::abs(t)) * 2) throw IntegrationError("dopri5: non-finite state at t = " + std::to_string(t));
      h /= 10;
      ++st.rejected;
      continue;
    }
    if (e <= 1) {
      // Dense output on [t, t + h] for every requested time inside it.
      while (next < times.size() && times[next] <= t + h) {
        const double th = (times[next] - t) / h, th1 = 1 - th;
        const Vec r1 = x, r2 = xn - x, r3 = h * k1 - r2, r4 = r2 - h * k7 - r3;
        const Vec r5 = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
        out.push_back(r1 + th * (r2 + th1 * (r3 + th * (r4 + th1 * r5))));
        ++next;
      }
      t += h;
      x = xn;
      k1 = k7;
      ++st.steps;
    } else {
      ++st.rejected;
    }
    // Standard controller: safety 0.9, order 5, growth limited to [0.2, 5].
    h *= std::clamp(0.9 * std::pow(std::max(e, 1e-10), -0.2), 0.2, 5.0);
  }
  if (stats) *stats = st;
  return out;
}

}  // namespace omnigen
