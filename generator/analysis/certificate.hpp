// `omnigen check`: the nonholonomicity and controllability certificate of a plane layout.
//  - constraints: the rolling constraint matrix, its rank, the integrable combinations with their integrals
//    (Zeidis Eq. 16), the nonholonomic ones, the nonzero bracket coefficients (Eq. 19), the rank of the
//    constraint distribution and of its Lie closure (Frobenius; Rashevsky-Chow), the reachable dimension;
//  - controllability: rank G (Borisov Eq. 4.3-4.5, Prop. 1), wheels acting as one, rank of the control fields
//    with their brackets with the drift (Sec. 4.1);
//  - free motion (Borisov Sec. 3): Gamma's eigenvalues, the special axes and origin O' of Eq. (3.1), xi, the case,
//    a1, a2, b (Eq. 3.2/3.3), the energy and linear integral, the bifurcation curves.
// Numbers are at the spec's parameter values; ranks are decided on them (numeric_rank.hpp: rank at 1e-9 sigma_max,
// "nearly degenerate" below 1e-6); formulas are symbolic or numeric (certificate_formulas.hpp says which and when).
#pragma once

#include <string>
#include <vector>

#include "analysis/certificate_formulas.hpp"
#include "analysis/controllability.hpp"
#include "formalism/chaplygin.hpp"

namespace omnigen {

struct FreeMotion {
  double gamma1 = 0, gamma2 = 0;      // eigenvalues of Gamma
  double axis_angle = 0;              // angle of the special axis e1' from body x (rad)
  double origin_x = 0, origin_y = 0;  // O' in the body frame
  double xi1 = 0, xi2 = 0;            // centre of mass in the special axes
  int kase = 3;                       // 1, 2 or 3
  double a1 = 0, a2 = 0, b = 0;       // Eq. (3.2)/(3.3); b = 0 in case 3
  double omega0 = 0;                  // frequency of omega(phi): case 1 (a1+a2+b)/(a1 a2 b), case 2 (a1+b)/(a1 a2 b), squared; 0 in case 3 (omega0 = F there)
  double m = 0, Ihat = 0;
  // Integrals in the original body frame: E = z^T S z / 2, F = f . (v1, v2, omega).
  double energy[3][3] = {};
  double linear[3] = {};
  std::string sigma1, sigma2;  // bifurcation curves h(f)
};

struct Certificate {
  std::string name;
  int wheels = 0;
  int configuration_dim = 0;
  int constraint_rank = 0;
  int distribution_rank = 0;
  int closure_rank = 0;
  int reachable_dim = 0;
  RankInfo constraint_info, distribution_info, closure_info, control_fields_info;  // rank G: control.G
  int closure_headings = 0;                  // headings phi the Lie closure was evaluated at (its rank: the largest)
  std::string formulas;                      // "symbolic" or "numeric"
  std::string formulas_reason;
  std::vector<std::string> warnings;         // "nearly degenerate: ..."
  std::vector<std::string> constraint_rows;  // "rate_w = ..."
  std::vector<std::string> independent;      // wheel names
  std::vector<std::string> integrable;       // formulas
  std::vector<std::string> nonholonomic;     // formulas
  std::vector<std::string> brackets;         // "alpha_12 = ..."
  ControllabilityReport control;
  bool controllable = false;
  int control_fields_rank = 0;               // rank of {X_i, [X_0, X_i]} in the 6-dimensional phase space
  FreeMotion free;
  std::string energy_formula;                // E = T on the constraint
  CertificateFormulas detail;                // the formulas' numbers (numeric mode): P, W, bracket coefficients
};

Certificate make_certificate(const Spec& spec, const PlaneEquations& eq, const std::vector<std::string>& independent,
                             FormulaMode formulas = FormulaMode::automatic);

std::string certificate_text(const Certificate& c);
std::string certificate_json(const Certificate& c);

// Free motion analysis from S at the parameter values (also used by tests).
FreeMotion analyse_free_motion(const Spec& spec, const PlaneEquations& eq);

}  // namespace omnigen
