// Friction of the body on the floor (spec: platform.friction; on a sphere also vehicle.friction) as generalised
// forces on the quasi-velocities, one law for both surfaces: with v_c the velocity of the whole vehicle's centre of
// mass, the force
//     F_c = -coulomb v_c / sqrt(|v_c|^2 + eps^2) - viscous v_c
// acts at the centre of mass, and the moment about the floor's normal is -yaw_coulomb w_n / sqrt(w_n^2 + eps_yaw^2)
// - yaw_viscous w_n, w_n the turn rate about that normal. By virtual power (F_c . v_c + M w_n = Q . z):
//  - plane, z = (v1, v2, omega): v_c = (v1 - omega c_y, v2 + omega c_x), w_n = omega, Q = C^T F_c + (0, 0, M) with
//    C = [[1, 0, -c_y], [0, 1, c_x]];
//  - sphere, z = omega (body axes, about the sphere's centre O): v_c = omega x r_c, w_n = (omega, n) with n the unit
//    radius through r_c, Q = r_c x F_c + M n.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <vector>

namespace omnigen {

struct BodyFrictionCoefficients {
  GiNaC::ex coulomb, viscous, yaw_coulomb, yaw_viscous, eps, eps_yaw;  // a zero coefficient drops its term
  GiNaC::ex com_x, com_y;  // the whole vehicle's centre of mass, body frame (plane only)
};

// The law, shared by the plane and the sphere: the force per unit of v_c (F_c = -per_speed v_c) at |v_c|^2 =
// speed2, and the moment at the turn rate w_n about the normal.
GiNaC::ex body_friction_per_speed(const BodyFrictionCoefficients& k, const GiNaC::ex& speed2);
GiNaC::ex body_friction_moment(const BodyFrictionCoefficients& k, const GiNaC::ex& turn_rate);

// The force at the centre of mass (body axes) for its velocity (vcx, vcy), and the yaw moment at yaw rate omega.
struct BodyFrictionLoad {
  GiNaC::ex fx, fy, moment;
};
BodyFrictionLoad body_friction_load(const BodyFrictionCoefficients& k, const GiNaC::ex& vcx, const GiNaC::ex& vcy,
                                    const GiNaC::ex& omega);

// Q_v1, Q_v2, Q_omega at the quasi-velocities z.
std::vector<GiNaC::ex> body_friction_forces(const BodyFrictionCoefficients& k, const std::vector<GiNaC::ex>& z);

// On a sphere: the force F_c (body axes, at r_c), the moment M about n and Q = r_c x F_c + M n at omega.
struct SphereBodyFriction {
  std::array<GiNaC::ex, 3> force;
  GiNaC::ex moment;
  std::vector<GiNaC::ex> Q;
};
SphereBodyFriction sphere_body_friction(const BodyFrictionCoefficients& k, const std::array<GiNaC::ex, 3>& com,
                                        const std::array<GiNaC::ex, 3>& normal, const std::vector<GiNaC::ex>& omega);

}  // namespace omnigen
