// The formulas `omnigen check` prints (rolling constraints, integrable relations, nonholonomic constraints, bracket
// coefficients of Zeidis Eq. 19, the energy), in one of two forms:
//  - symbolic: exact GiNaC expressions of the named parameters (Chaplygin's maps by derive_chaplygin);
//  - numeric: every parameter and number at its value, from the constraint matrix B in doubles, with the bracket
//    coefficients in closed form: for z = P qdot (P = B_I^-1) and m_0 = P_0i P_2j - P_0j P_2i,
//    m_1 = P_1i P_2j - P_1j P_2i,  alpha_ij = -m_1 cos(phi) - m_0 sin(phi),  beta_ij = m_0 cos(phi) - m_1 sin(phi).
// The automatic choice is symbolic only where the formulas stay small: every number in B and S a rational of at
// most 6 digits, no trigonometric function of a number left (cos(3853/1000)), at most 12 parameters in B, n <= 8.
// Measured decimals (positions and angles to 17 digits) therefore print numerically, in milliseconds.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "analysis/numeric_rank.hpp"  // certificate_number
#include "formalism/plane.hpp"

namespace omnigen {

enum class FormulaMode { automatic, symbolic, numeric };

struct CertificateFormulas {
  std::string mode;    // "symbolic" or "numeric"
  std::string reason;  // why (one phrase)
  std::vector<std::string> constraint_rows;  // "rate_w = ..."
  std::vector<size_t> independent;           // wheel indices (empty unless controllable)
  std::vector<std::string> integrable;       // "phi = ... + C1", "angle_w = ... + C2"
  std::vector<std::string> nonholonomic;     // "xdot = ...", "ydot = ..."
  std::vector<std::string> brackets;         // "alpha_12 = ..."
  std::string energy;                        // E = T on the constraint
  // Numeric mode: z = P qdot and all wheel rates W qdot at the values; per pair (i < j) of independent
  // coordinates (alpha cos, alpha sin, beta cos, beta sin) coefficients.
  Eigen::MatrixXd P, W;
  std::vector<std::array<double, 4>> bracket_coefficients;
};

// The automatic choice for this spec (reason filled).
FormulaMode choose_formula_mode(const Spec& spec, const PlaneEquations& eq, std::string& reason);

// `independent` are wheel names (empty: automatic); `chaplygin` = the layout is controllable (else only the
// constraint rows and the energy).
CertificateFormulas certificate_formulas(const Spec& spec, const PlaneEquations& eq, const std::vector<std::string>& independent,
                                         bool chaplygin, FormulaMode mode);

}  // namespace omnigen
