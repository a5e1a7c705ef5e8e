// Chaplygin's equations for the plane vehicle (Zeidis & Zimmermann 2019, Sec. 3, Eq. 21-25, 59-67), and the
// pseudo-inverse model robotics papers use (their Eq. 31-43), with or without its nonholonomic terms (Eq. 47-57).
//
// Generalized coordinates q = (x, y, phi, angle_1..angle_n). Independent coordinates are m wheel angles; the body
// velocity is z = P qdot and all wheel rates are W qdot with constant P, W. Then phi = P_phi . q (+ const) is
// integrable, and so is every dependent wheel angle; (xdot, ydot) = R(phi) P_xy qdot is not (the bracket
// coefficients alpha_ij, beta_ij of Eq. 19 do not all vanish). Chaplygin's equations read
//     M* qddot + P_s(qdot) = Q,   T* = qdot^T M* qdot / 2,   Q = W^T tau,
//     P_s = sum_k (dT/dxdot alpha_ks + dT/dydot beta_ks) qdot_k          (Eq. 23/25)
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

#include "formalism/plane.hpp"

namespace omnigen {

struct ChaplyginEquations {
  std::string kind;                  // "chaplygin", "pseudoinverse" (Lagrange II) or "pseudoinverse_nh"
  std::vector<size_t> independent;   // wheels whose angles are the independent coordinates
  std::vector<GiNaC::ex> q, qdot;    // angle_<wheel>, rate_<wheel> of those wheels
  GiNaC::matrix P;                   // 3 x m: z = (v1, v2, omega) = P qdot
  GiNaC::matrix W;                   // n x m: all wheel rates = W qdot
  GiNaC::matrix Mstar;               // m x m
  std::vector<GiNaC::ex> extra;      // P_s, quadratic in qdot (zero for Lagrange II)
  std::vector<GiNaC::ex> forces;     // Q_s = (W^T tau)_s
  std::vector<GiNaC::ex> a, b;       // xdot = a . qdot, ydot = b . qdot (functions of phi)
  GiNaC::matrix alpha, beta;         // bracket coefficients, Eq. (19)/(49), functions of phi
  std::vector<std::pair<GiNaC::ex, GiNaC::ex>> integrable;  // holonomic relations lhs = rhs (+ constant)
};

// Exact Chaplygin equations with the given independent wheels (names); empty = automatic, the best-conditioned
// triple of the constraint matrix. Throws UserError for unknown names or a singular choice.
ChaplyginEquations derive_chaplygin(const Spec& spec, const PlaneEquations& eq, const std::vector<std::string>& independent);

// The pseudo-inverse model: z = B^+ rates with B^+ = (B^T B)^-1 B^T, all n wheel angles independent;
// with_nonholonomic_terms adds the P_s of Eq. (51), otherwise Lagrange's equations of the second kind (Eq. 40-43).
ChaplyginEquations derive_pseudoinverse(const PlaneEquations& eq, bool with_nonholonomic_terms);

// The equations for given maps z = P qdot, rates = W qdot and the unconstrained T = (z, rates)^T M (z, rates)/2;
// the entries may be symbols standing for prepared constants (the emitter's use), or expressions.
ChaplyginEquations chaplygin_equations(const PlaneEquations& eq, const GiNaC::matrix& M, const GiNaC::matrix& P,
                                       const GiNaC::matrix& W, std::vector<size_t> independent, std::vector<GiNaC::ex> q,
                                       std::vector<GiNaC::ex> qdot, std::string kind, bool with_extra);

// Indices of the named independent wheels (empty: automatic); throws UserError for unknown or dependent choices.
std::vector<size_t> resolve_independent(const Spec& spec, const PlaneEquations& eq, const std::vector<std::string>& names);

// The automatic choice: indices of the three wheels whose constraint rows are best conditioned.
std::vector<size_t> best_conditioned_triple(const Spec& spec, const PlaneEquations& eq);

}  // namespace omnigen
