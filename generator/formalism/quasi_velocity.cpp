#include "formalism/quasi_velocity.hpp"

#include <stdexcept>

#include "symbolic/polynomial.hpp"

namespace omnigen {

using GiNaC::ex;
using GiNaC::matrix;

QuasiVelocityAlgebra se2_algebra(const ex& v1, const ex& v2, const ex& omega) {
  QuasiVelocityAlgebra a;
  a.name = "se2";
  a.w = {v1, v2, omega};
  a.coadjoint = [](const std::vector<ex>& w, const std::vector<ex>& p) {
    // J p = (-p2, p1); -omega J p_v = (omega p2, -omega p1); -(J v, p_v) = v2 p1 - v1 p2.
    return std::vector<ex>{w[2] * p[1], -w[2] * p[0], w[1] * p[0] - w[0] * p[1]};
  };
  return a;
}

QuasiVelocityAlgebra so3_algebra(const ex& omega1, const ex& omega2, const ex& omega3) {
  QuasiVelocityAlgebra a;
  a.name = "so3";
  a.w = {omega1, omega2, omega3};
  a.coadjoint = [](const std::vector<ex>& w, const std::vector<ex>& p) {
    return std::vector<ex>{p[1] * w[2] - p[2] * w[1], p[2] * w[0] - p[0] * w[2], p[0] * w[1] - p[1] * w[0]};
  };
  return a;
}

QuasiVelocityEquations derive_quasi_velocity(const QuasiVelocityProblem& pr) {
  const auto& w = pr.algebra.w;
  const auto& s = pr.internal;
  const size_t k = w.size(), n = s.size();
  if (pr.constraints.size() != n || pr.torques.size() != n)
    throw std::invalid_argument("one constraint and one torque per internal velocity expected");
  std::vector<ex> all = w;
  all.insert(all.end(), s.begin(), s.end());

  // Mass matrix blocks: T = 1/2 (w, s)^T M (w, s) with coefficients free of the velocities.
  const matrix M = quadratic_form(pr.kinetic_energy, all);
  matrix Mww(k, k), Mws(k, n), Mss(n, n);
  for (size_t a = 0; a < k; ++a) {
    for (size_t b = 0; b < k; ++b) Mww(a, b) = M(a, b);
    for (size_t b = 0; b < n; ++b) Mws(a, b) = M(a, k + b);
  }
  for (size_t a = 0; a < n; ++a)
    for (size_t b = 0; b < n; ++b) Mss(a, b) = M(k + a, k + b);

  // Constraints f_i = s_i - (B w)_i: read off B and check the form.
  matrix B(n, k);
  for (size_t i = 0; i < n; ++i) {
    const std::vector<ex> g = linear_form(pr.constraints[i], all);
    for (size_t j = 0; j < n; ++j)
      if (!(g[k + j] - (i == j ? 1 : 0)).is_zero()) throw std::invalid_argument("constraint i must be s_i - (B w)_i");
    for (size_t a = 0; a < k; ++a) B(i, a) = -g[a];
  }

  // On the constraint s = B w, hence sdot = B wdot; write the multiplier equations as linear in wdot.
  // d/dt dT/ds = (Mws^T + Mss B) wdot = lambda + tau  =>  lambda = L wdot - tau.
  const matrix L = Mws.transpose().add(Mss.mul(B));
  // Group part: (Mww + Mws B) wdot = K(w, p) + (df/dw)^T lambda + Q with df/dw = -B:
  //   (Mww + Mws B + B^T L) wdot = K + B^T tau + Q.
  const matrix Bt = B.transpose();
  matrix S = Mww.add(Mws.mul(B)).add(Bt.mul(L));
  const matrix P = Mww.add(Mws.mul(B));

  std::vector<ex> p(k);
  for (size_t a = 0; a < k; ++a) {
    ex pa = 0;
    for (size_t b = 0; b < k; ++b) pa += P(a, b) * w[b];
    p[a] = pa;
  }
  const std::vector<ex> K = pr.algebra.coadjoint(w, p);
  matrix X0(k, 1), G(k, n);
  for (size_t a = 0; a < k; ++a) {
    X0(a, 0) = K[a] + (pr.group_forces.empty() ? ex(0) : pr.group_forces[a]);
    for (size_t i = 0; i < n; ++i) G(a, i) = Bt(a, i);
  }

  // Energy on the constraint: T(w, B w) = w^T S w / 2, since S is exactly the Hessian of T restricted to s = B w.
  ex energy = 0;
  for (size_t a = 0; a < k; ++a)
    for (size_t b = 0; b < k; ++b) energy += S(a, b) * w[a] * w[b] / 2;
  QuasiVelocityEquations eq;
  eq.S = S;
  eq.X0 = X0;
  eq.G = G;
  eq.B = B;
  eq.P = P;
  eq.L = L;
  eq.M = M;
  eq.energy = energy;
  return eq;
}

}  // namespace omnigen
