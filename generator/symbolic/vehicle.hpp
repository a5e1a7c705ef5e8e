// The symbolic vehicle on a plane: symbols for the quasi-velocities and wheel rates, the kinetic energy of
// platform + wheels built body by body, and the rolling constraints. Everything the formalisms start from.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "spec/spec.hpp"

namespace omnigen {

struct SymbolicWheel {
  std::string name;
  GiNaC::ex x, y;                // centre, body frame
  GiNaC::ex drive_x, drive_y;    // tau_i
  GiNaC::ex roller_x, roller_y;  // a_i
  GiNaC::ex cos_gamma;           // a_i . tau_i
  GiNaC::ex radius, mass, inertia_axial, inertia_diametral;
  GiNaC::realsymbol rate;   // rate_<name>: spin rate (rad/s)
  GiNaC::realsymbol angle;  // angle_<name>
  GiNaC::realsymbol torque; // tau_<name>: axle torque (input)
};

struct Vehicle {
  std::string name;
  GiNaC::realsymbol x, y, phi;     // pose of O in the world
  GiNaC::realsymbol v1, v2, omega; // quasi-velocities: velocity of O in body axes, yaw rate
  std::vector<SymbolicWheel> wheels;

  // Borisov's totals (Sec. 2): m, I about O, r_c (centre of mass of the whole system, body frame).
  GiNaC::ex mass, inertia_O, com_x, com_y;

  // T(v1, v2, omega, rate_i) of platform + wheels, unconstrained.
  GiNaC::ex kinetic_energy;
  // f_i = rate_i - (V_Ki . a_i) / (r_i cos gamma_i) = 0, normalised so that d f_i / d rate_i = 1; with this
  // normalisation the multiplier lambda_i is the torque the constraint exerts on wheel i's spin (N m).
  std::vector<GiNaC::ex> constraints;
};

Vehicle build_vehicle(const Spec& spec);

}  // namespace omnigen
