// The symbolic vehicle on a sphere (Borisov, Kilin, Mamaev 2015, Sec. 5): a rigid body turning about the sphere's
// centre O with angular velocity omega (body axes), wheels spinning about their axles. Kinetic energy body by body
// and the rolling constraints from the contact-point velocity; the formalism (formalism/sphere.cpp) starts here.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "spec/spec.hpp"

namespace omnigen {

using Ex3 = std::array<GiNaC::ex, 3>;

// The geometry and inertia a sphere vehicle is built from, as expressions (from a spec, or fully symbolic in tests).
struct SphereWheelGeometry {
  std::string name;
  Ex3 r;       // centre, body frame (origin O at the sphere's centre)
  Ex3 n;       // axle, unit
  Ex3 alpha;   // roller axis at the contact (any length: the constraint is homogeneous in it)
  GiNaC::ex radius, mass, inertia_axial, inertia_diametral;
  GiNaC::ex s_override;  // empty (0 terms) = none; else Borisov's s_i replaces the geometric one
  bool has_s_override = false;
};

struct SphereGeometry {
  std::string name;
  bool inside = true;   // sigma = +1 inside, -1 outside
  GiNaC::ex R, g;
  GiNaC::ex platform_mass;     // m0
  Ex3 platform_moment;         // m0 c0 (first moment about O), so that m0 = 0 is allowed
  GiNaC::matrix platform_inertia = GiNaC::matrix(3, 3);  // about O
  std::vector<SphereWheelGeometry> wheels;
};

struct SphereWheel {
  SphereWheelGeometry geo;
  Ex3 rho;                  // r_i x alpha_i
  GiNaC::ex s;              // Borisov's s_i as used by the model
  GiNaC::ex s_geometric;    // sigma (n_i x r_i, alpha_i) / R
  GiNaC::realsymbol rate, angle, torque;
};

struct SphereVehicle {
  std::string name;
  bool inside = true;
  GiNaC::ex R, g;
  std::array<GiNaC::realsymbol, 3> omega;  // omega1..3: angular velocity, body axes
  std::array<GiNaC::realsymbol, 3> gamma;  // gamma1..3: the upward vertical, body axes
  std::vector<SphereWheel> wheels;
  GiNaC::ex mass;           // m, total
  Ex3 moment;               // m r0, total first moment about O
  GiNaC::matrix inertia = GiNaC::matrix(3, 3);  // I of Eq. (5.1): the whole vehicle about O
  GiNaC::ex kinetic_energy; // T(omega, rate_i), Eq. (5.1)
  // f_i = rate_i - (B omega)_i = 0 from (V_Qi, alpha_i) = 0, normalised to d f_i / d rate_i = 1 (lambda_i is then
  // the torque on wheel i's spin, N m).
  std::vector<GiNaC::ex> constraints;
  Ex3 gravity_torque;       // -g (m r0) x gamma
  GiNaC::ex potential;      // g (m r0, gamma)
};

// prepare, if given, replaces each wheel's constraint coefficients ("b_<wheel>": f_i = rate_i + (b_i, omega)).
SphereVehicle build_sphere_vehicle(const SphereGeometry& geo, const std::function<Ex3(const std::string& what, const Ex3&)>& prepare = {});
// prepare, if given, replaces each wheel vector (what: "r_<wheel>", "n_<wheel>", "alpha_<wheel>") before anything is
// built from it (the emitter makes the components prepared constants).
SphereGeometry sphere_geometry(const Spec& spec, const std::function<Ex3(const std::string& what, const Ex3&)>& prepare = {});

}  // namespace omnigen
