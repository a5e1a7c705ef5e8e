// The plane instance of the quasi-velocity derivation: SE(2), state (x, y, phi, v1, v2, omega), Borisov Eq. (2.3).
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "formalism/quasi_velocity.hpp"
#include "symbolic/vehicle.hpp"

namespace omnigen {

struct PlaneEquations {
  Vehicle vehicle;
  QuasiVelocityEquations qv;       // in w = (v1, v2, omega)
  std::vector<GiNaC::ex> kinematics;  // xdot, ydot, phidot
  std::vector<GiNaC::ex> state() const;  // x, y, phi, v1, v2, omega
  std::vector<GiNaC::ex> inputs() const; // tau_<wheel>
};

PlaneEquations derive_plane(const Spec& spec);

}  // namespace omnigen
