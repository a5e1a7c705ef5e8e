// The inertial-parameter regressor of the plane equations. With the geometry (positions, radii, roller angles),
// the actuator constants and eps fixed, the inverse-dynamics residual
//     r(z, zdot, u) = S zdot - X0(z) - G tau_axle(u, B z)
// is linear in the masses, inertias and friction coefficients theta: r = Y(z, zdot) theta - bu(z, u).
// The base parameters are the combinations of theta that Y can see: columns of Y that are combinations of
// earlier columns (with coefficients in the geometry, checked symbolically) are folded into those.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "formalism/plane.hpp"
#include "spec/spec.hpp"

namespace omnigen {

struct Regressor {
  std::vector<GiNaC::ex> theta;    // parameter symbols r is linear in, in spec order
  std::vector<GiNaC::ex> zdot;     // v1dot, v2dot, omegadot
  std::vector<GiNaC::ex> inputs;   // the wheels' input symbols (tau_/current_/voltage_/pwm_)
  GiNaC::matrix Y;                 // 3 x ntheta, in z, zdot and geometry
  GiNaC::matrix bu;                // 3 x 1, in z, u and geometry: the theta-free part, r = Y theta - bu
  std::vector<int> base_columns;   // columns of Y that stay (one base parameter each)
  std::vector<GiNaC::ex> base;     // base parameter k = theta[base_columns[k]] + sum coefficient * theta[dependent]
  std::vector<std::string> base_formulas;  // the same, printed in a canonical (run-independent) order
};

// `fold`: parameters replaced by their values (they are then neither theta nor geometry symbols).
Regressor derive_regressor(const Spec& spec, const PlaneEquations& eq, const GiNaC::exmap& fold);

// Prints an expression with sums and products in sorted order, so the text is the same in every run.
std::string canonical_string(const GiNaC::ex& e);

}  // namespace omnigen
