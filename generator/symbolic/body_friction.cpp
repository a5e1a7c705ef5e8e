#include "symbolic/body_friction.hpp"

namespace omnigen {

using GiNaC::ex;

BodyFrictionLoad body_friction_load(const BodyFrictionCoefficients& k, const ex& vcx, const ex& vcy, const ex& omega) {
  // Force per unit of v_c: viscous plus the smoothed Coulomb law (its magnitude tends to `coulomb` above eps).
  ex per_speed = 0;
  if (!k.coulomb.is_zero()) per_speed += k.coulomb / GiNaC::sqrt(vcx * vcx + vcy * vcy + k.eps * k.eps);
  if (!k.viscous.is_zero()) per_speed += k.viscous;
  const ex fx = -per_speed * vcx, fy = -per_speed * vcy;
  ex moment = 0;
  if (!k.yaw_coulomb.is_zero()) moment -= k.yaw_coulomb * omega / GiNaC::sqrt(omega * omega + k.eps_yaw * k.eps_yaw);
  if (!k.yaw_viscous.is_zero()) moment -= k.yaw_viscous * omega;
  return {fx, fy, moment};
}

std::vector<ex> body_friction_forces(const BodyFrictionCoefficients& k, const std::vector<ex>& z) {
  const BodyFrictionLoad f = body_friction_load(k, z[0] - z[2] * k.com_y, z[1] + z[2] * k.com_x, z[2]);
  return {f.fx, f.fy, k.com_x * f.fy - k.com_y * f.fx + f.moment};
}

}  // namespace omnigen
