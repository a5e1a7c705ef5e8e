// Friction of the body on the floor (spec: platform.friction) as generalised forces on the quasi-velocities
// z = (v1, v2, omega). With v_c = (v1 - omega c_y, v2 + omega c_x) the velocity of the whole vehicle's centre of
// mass c (body frame), the force
//     F_c = -coulomb v_c / sqrt(|v_c|^2 + eps^2) - viscous v_c
// acts at c, and the yaw moment is -yaw_coulomb omega / sqrt(omega^2 + eps_yaw^2) - yaw_viscous omega. By virtual
// power (F_c . v_c + M omega = Q . z) the generalised forces are Q = C^T F_c + (0, 0, M), C = [[1, 0, -c_y], [0, 1, c_x]].
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace omnigen {

struct BodyFrictionCoefficients {
  GiNaC::ex coulomb, viscous, yaw_coulomb, yaw_viscous, eps, eps_yaw;  // a zero coefficient drops its term
  GiNaC::ex com_x, com_y;  // the whole vehicle's centre of mass, body frame
};

// The force at the centre of mass (body axes) for its velocity (vcx, vcy), and the yaw moment at yaw rate omega.
struct BodyFrictionLoad {
  GiNaC::ex fx, fy, moment;
};
BodyFrictionLoad body_friction_load(const BodyFrictionCoefficients& k, const GiNaC::ex& vcx, const GiNaC::ex& vcy,
                                    const GiNaC::ex& omega);

// Q_v1, Q_v2, Q_omega at the quasi-velocities z.
std::vector<GiNaC::ex> body_friction_forces(const BodyFrictionCoefficients& k, const std::vector<GiNaC::ex>& z);

}  // namespace omnigen
