// A linearly implicit (Rosenbrock) method for stiff runs, using the model's Jacobian: ROS2 of Verwer, Spee,
// Blom & Hundsdorfer (1999), order 2, L-stable, gamma = 1 + 1/sqrt(2). Each step solves two linear systems with
// the same matrix (E - gamma h J), so one LU factorisation per step. Adaptive with the embedded first-order
// solution; the error estimate is h (k1 + k2) / 2.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <vector>

#include "omnigen/integrate.hpp"

namespace omnigen {

// J(t, x, J): the Jacobian d f / d x, row-major storage is Eigen's default column-major here (a MatrixXd).
using Jacobian = std::function<void(double t, const Vec& x, Eigen::MatrixXd& J)>;

struct Ros2Options {
  double rtol = 1e-6;
  double atol = 1e-6;
  double h0 = 1e-4;
  double h_min = 1e-14;
  long max_steps = 10000000;
};

// One ROS2 step from (t, x) of size h; writes the new state and the local error estimate. The system is treated as
// autonomous in the Jacobian (dependence of f on t enters through f only), which keeps order 2 for our models,
// whose right-hand sides do not depend on t.
inline void ros2_step(const Rhs& f, const Jacobian& jac, double t, const Vec& x, double h, Vec& xn, Vec& err) {
  const double gamma = 1.0 + 1.0 / std::sqrt(2.0);
  const Eigen::Index n = x.size();
  Eigen::MatrixXd J(n, n);
  jac(t, x, J);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Eigen::MatrixXd::Identity(n, n) - gamma * h * J);
  Vec f0(n), f1(n);
  f(t, x, f0);
  const Vec k1 = lu.solve(f0);
  f(t + h, x + h * k1, f1);
  const Vec k2 = lu.solve(f1 - 2 * k1);
  xn = x + 1.5 * h * k1 + 0.5 * h * k2;
  err = 0.5 * h * (k1 + k2);
}

// Fixed step.
inline Vec ros2(const Rhs& f, const Jacobian& jac, double t0, Vec x, double h, long steps) {
  Vec xn(x.size()), err(x.size());
  for (long s = 0; s < steps; ++s) {
    ros2_step(f, jac, t0 + static_cast<double>(s) * h, x, h, xn, err);
    if (!xn.allFinite()) throw IntegrationError("ros2: non-finite state at t = " + std::to_string(t0 + static_cast<double>(s) * h));
    x = xn;
  }
  return x;
}

// Adaptive, states at the requested increasing times (the step is cut to land on each).
inline std::vector<Vec> ros2(const Rhs& f, const Jacobian& jac, double t0, const Vec& x0, const std::vector<double>& times,
                             const Ros2Options& opt = {}) {
  std::vector<Vec> out;
  Vec x = x0, xn(x0.size()), err(x0.size());
  double t = t0, h = opt.h0;
  long steps = 0;
  for (double target : times) {
    while (t < target) {
      if (++steps > opt.max_steps) throw IntegrationError("ros2: too many steps at t = " + std::to_string(t));
      if (h < opt.h_min * std::max(1.0, std::abs(t)) && h < target - t) throw IntegrationError("ros2: step size underflow at t = " + std::to_string(t));
      const double hs = std::min(h, target - t);
      ros2_step(f, jac, t, x, hs, xn, err);
      double e = 0;
      for (Eigen::Index i = 0; i < x.size(); ++i) {
        const double sc = opt.atol + opt.rtol * std::max(std::abs(x(i)), std::abs(xn(i)));
        e = std::max(e, std::abs(err(i)) / sc);
      }
      if (!std::isfinite(e)) e = 1e10;
      if (e <= 1) {
        t += hs;
        x = xn;
      }
      // Error ~ h^2 for the first-order embedded estimate: exponent 1/2, safety 0.9, growth in [0.2, 4].
      h = hs * std::clamp(0.9 / std::sqrt(std::max(e, 1e-12)), 0.2, 4.0);
    }
    out.push_back(x);
  }
  return out;
}

}  // namespace omnigen
