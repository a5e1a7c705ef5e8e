// Equations of motion in quasi-velocities with undetermined multipliers (Borisov, Kilin, Mamaev 2015, Sec. 2;
// Sec. 5 on the sphere), for any group of quasi-velocities:
//
//     d/dt (dT/dw) = K(w, dT/dw) + sum_k lambda_k df_k/dw + Q_w        (group part: SE(2) on the plane, SO(3) ...)
//     d/dt (dT/ds_i) = lambda_i + tau_i                                 (internal velocities: wheel spins)
//     f_i = s_i - (B w)_i = 0                                           (rolling constraints, linear in w)
//
// The multipliers are eliminated symbolically, giving S wdot = X0(w) + G tau and lambda = L wdot - tau.
// The plane and the sphere are two instances of this one derivation; each supplies its K (the coadjoint term).
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <string>
#include <vector>

namespace omnigen {

// The quasi-velocity algebra: the names of w and the coadjoint term K(w, p) of its Euler-Poincare equations.
struct QuasiVelocityAlgebra {
  std::string name;  // "se2", "so3"
  std::vector<GiNaC::ex> w;
  std::function<std::vector<GiNaC::ex>(const std::vector<GiNaC::ex>& w, const std::vector<GiNaC::ex>& p)> coadjoint;
};

// se(2) with w = (v1, v2, omega): K_v = -omega J p_v, K_omega = -(J v, p_v)  (Borisov Eq. before 2.2).
QuasiVelocityAlgebra se2_algebra(const GiNaC::ex& v1, const GiNaC::ex& v2, const GiNaC::ex& omega);

// so(3) with w = omega (body axes): d/dt p + omega x p = ..., so K(omega, p) = p x omega (Borisov Sec. 5).
QuasiVelocityAlgebra so3_algebra(const GiNaC::ex& omega1, const GiNaC::ex& omega2, const GiNaC::ex& omega3);

struct QuasiVelocityProblem {
  QuasiVelocityAlgebra algebra;
  std::vector<GiNaC::ex> internal;     // s_i: wheel rates
  std::vector<GiNaC::ex> torques;      // tau_i, generalized forces on s_i
  std::vector<GiNaC::ex> group_forces; // Q_w (empty = 0)
  GiNaC::ex kinetic_energy;            // T(w, s), quadratic, coefficients free of w and s
  std::vector<GiNaC::ex> constraints;  // f_i, with df_i/ds_j = delta_ij
};

struct QuasiVelocityEquations {
  GiNaC::matrix S;       // k x k, symmetric: the reduced mass matrix
  GiNaC::matrix X0;      // k x 1, quadratic in w (the drift)
  GiNaC::matrix G;       // k x n: input matrix for the torques tau
  GiNaC::matrix B;       // n x k: wheel rates s = B w on the constraint
  GiNaC::matrix P;       // k x k: momentum dT/dw = P w on the constraint
  GiNaC::matrix L;       // n x k: reactions lambda = L wdot - tau
  GiNaC::matrix M;       // (k+n) x (k+n): T = (w, s)^T M (w, s) / 2, unconstrained
  GiNaC::ex energy;      // T on the constraint, quadratic in w
};

// Throws std::invalid_argument if T is not quadratic with constant coefficients or a constraint is not of the
// form s_i - (B w)_i.
QuasiVelocityEquations derive_quasi_velocity(const QuasiVelocityProblem& problem);

}  // namespace omnigen
