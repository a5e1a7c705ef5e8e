// Contact forces and normal loads (issue 17, docs/contact.md) on the plane and on a sphere: the ground force at each
// wheel from the constraint reaction, the normal loads from the balance of the whole vehicle, and the friction
// coefficients.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "emit/model_builder.hpp"
#include "spec/spec.hpp"
#include "symbolic/sphere_vehicle.hpp"

namespace omnigen::emit {

// The parameter-only constants, hoisted into prepare(); call before ModelBuilder::finish_constants().
struct ContactConstants {
  GiNaC::matrix force_map;  // nw x 2: F_i = force_map[i] * lambda_i (body frame), = -a_i / (r_i cos gamma_i)
  GiNaC::matrix load_map;   // nw x 3: N = load_map * (W, sum N_i x_i, sum N_i y_i), minimum norm (= A^-1 for 3)
  GiNaC::matrix bodies;     // (nw + 1) x 4: mass, x, y, height of the platform (row 0) and of each wheel
  GiNaC::matrix spin;       // nw x 3: axial inertia, drive direction tau_x, tau_y
  GiNaC::matrix mu;         // nw x 1, 0 where not given
  GiNaC::ex gravity;
};
ContactConstants hoist_contact_constants(ModelBuilder& b, const Spec& spec);

// Names of the body accelerations (v1dot, v2dot, omegadot) as locals of the routines that share them: the
// reactions, contact forces and normal loads.
inline constexpr const char* kBodyAccelerationNames[3] = {"acc_v1", "acc_v2", "acc_omega"};

// The motion quantities of the model, in state, input and constant symbols.
struct ContactMotion {
  std::vector<GiNaC::ex> z;     // (v1, v2, omega)
  GiNaC::matrix zdot;           // 3 x 1 body accelerations
  GiNaC::matrix B;              // nw x 3, constant: wheel spin rates = B z
  GiNaC::matrix rates;          // nw x 1 wheel spin rates
  GiNaC::matrix lambda;         // nw x 1 constraint torques on the spins, in zdot or in kBodyAccelerationNames
};

// contact_forces(x, u, c, F), normal_loads(x, u, c, N), friction_coefficients(c, mu), and the declarations
// com_height_given and mu_given (appended to the model's declarations).
std::vector<Routine> contact_routines(ModelBuilder& b, const Spec& spec, const ContactConstants& k, const ContactMotion& m);

// ---- on a sphere (docs/contact.md, "On a sphere") ----

// Parameter-only constants of a sphere vehicle, hoisted into prepare(); call before ModelBuilder::finish_constants().
// d: the hoisted contact directions r_i / |r_i| (3 x nw, column i), as the header's contact_directions gives them.
struct SphereContactConstants {
  GiNaC::matrix force_map;  // nw x 3: F_i = force_map[i] * lambda_i = alpha_i / (n_i . ((Q_i - r_i) x alpha_i)) lambda_i
  GiNaC::matrix load_map;   // nw x 3: N = load_map * (sum_i N_i e_i), minimum norm E^T (E E^T)^-1 (= E^-1 for 3)
  GiNaC::matrix moment;     // 3 x 1: m r0, the whole vehicle's first moment about the centre
  GiNaC::ex weight;         // g m
  GiNaC::matrix mu;         // nw x 1, 0 where not given
};
SphereContactConstants hoist_sphere_contact_constants(ModelBuilder& b, const Spec& spec, const SphereVehicle& v, const GiNaC::matrix& d);

// Names of the angular accelerations omegadot as locals of the sphere's contact routines.
inline constexpr const char* kSphereAccelerationNames[3] = {"acc_omega1", "acc_omega2", "acc_omega3"};

// The motion of the sphere model, in state, input and constant symbols.
struct SphereContactMotion {
  std::vector<GiNaC::ex> omega, gamma;  // body axes
  GiNaC::matrix omegadot;               // 3 x 1
  GiNaC::matrix L;                      // nw x 3: lambda = L omegadot - tau_axle
  std::vector<GiNaC::ex> axle;          // axle torques
  std::vector<GiNaC::ex> body_force;    // the body friction's force at the centre of mass, body axes (empty: none)
};

// contact_forces(x, u, c, F) with F[3 nw] (the tangential force Lambda_i alpha_i, body axes), normal_loads(x, u, c,
// N), friction_coefficients(c, mu), and the declaration mu_given (appended to the model's declarations).
std::vector<Routine> sphere_contact_routines(ModelBuilder& b, const Spec& spec, const SphereContactConstants& k,
                                             const SphereContactMotion& m);

}  // namespace omnigen::emit
