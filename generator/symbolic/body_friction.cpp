#include "symbolic/body_friction.hpp"

namespace omnigen {

using GiNaC::ex;

ex body_friction_per_speed(const BodyFrictionCoefficients& k, const ex& speed2) {
  // Viscous plus the smoothed Coulomb law (its magnitude tends to `coulomb` above eps).
  ex per_speed = 0;
  if (!k.coulomb.is_zero()) per_speed += k.coulomb / GiNaC::sqrt(speed2 + k.eps * k.eps);
  if (!k.viscous.is_zero()) per_speed += k.viscous;
  return per_speed;
}

ex body_friction_moment(const BodyFrictionCoefficients& k, const ex& w) {
  ex moment = 0;
  if (!k.yaw_coulomb.is_zero()) moment -= k.yaw_coulomb * w / GiNaC::sqrt(w * w + k.eps_yaw * k.eps_yaw);
  if (!k.yaw_viscous.is_zero()) moment -= k.yaw_viscous * w;
  return moment;
}

BodyFrictionLoad body_friction_load(const BodyFrictionCoefficients& k, const ex& vcx, const ex& vcy, const ex& omega) {
  const ex per_speed = body_friction_per_speed(k, vcx * vcx + vcy * vcy);
  return {-per_speed * vcx, -per_speed * vcy, body_friction_moment(k, omega)};
}

std::vector<ex> body_friction_forces(const BodyFrictionCoefficients& k, const std::vector<ex>& z) {
  const BodyFrictionLoad f = body_friction_load(k, z[0] - z[2] * k.com_y, z[1] + z[2] * k.com_x, z[2]);
  return {f.fx, f.fy, k.com_x * f.fy - k.com_y * f.fx + f.moment};
}

SphereBodyFriction sphere_body_friction(const BodyFrictionCoefficients& k, const std::array<ex, 3>& r,
                                        const std::array<ex, 3>& n, const std::vector<ex>& w) {
  // The centre of mass is fixed in the body, which turns about O: v_c = omega x r_c.
  const std::array<ex, 3> vc = {w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2], w[0] * r[1] - w[1] * r[0]};
  const ex per_speed = body_friction_per_speed(k, vc[0] * vc[0] + vc[1] * vc[1] + vc[2] * vc[2]);
  SphereBodyFriction f;
  f.force = {-per_speed * vc[0], -per_speed * vc[1], -per_speed * vc[2]};
  f.moment = body_friction_moment(k, w[0] * n[0] + w[1] * n[1] + w[2] * n[2]);
  const auto& F = f.force;
  f.Q = {r[1] * F[2] - r[2] * F[1] + f.moment * n[0], r[2] * F[0] - r[0] * F[2] + f.moment * n[1],
         r[0] * F[1] - r[1] * F[0] + f.moment * n[2]};
  return f;
}

}  // namespace omnigen
