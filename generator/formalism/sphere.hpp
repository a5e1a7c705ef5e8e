// The sphere instance of the quasi-velocity derivation: SO(3) about the sphere's centre, state (omega, gamma),
// Borisov Eq. (5.2) with the Poisson equation gammadot = gamma x omega. S is I-hat, the momentum map P is J-hat.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "formalism/quasi_velocity.hpp"
#include "symbolic/sphere_vehicle.hpp"

namespace omnigen {

struct SphereEquations {
  SphereVehicle vehicle;
  QuasiVelocityEquations qv;         // in w = omega: S = I-hat, P = J-hat, X0 = J-hat omega x omega - g m r0 x gamma
  std::vector<GiNaC::ex> poisson;    // gammadot = gamma x omega
  std::vector<GiNaC::ex> state() const;   // omega1..3, gamma1..3
  std::vector<GiNaC::ex> inputs() const;  // tau_<wheel>
};

SphereEquations derive_sphere(const SphereVehicle& vehicle);
SphereEquations derive_sphere(const Spec& spec);

}  // namespace omnigen
