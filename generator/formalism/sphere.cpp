#include "formalism/sphere.hpp"

namespace omnigen {

using GiNaC::ex;

std::vector<ex> SphereEquations::state() const {
  const auto& v = vehicle;
  return {v.omega[0], v.omega[1], v.omega[2], v.gamma[0], v.gamma[1], v.gamma[2]};
}

std::vector<ex> SphereEquations::inputs() const {
  std::vector<ex> u;
  for (const auto& w : vehicle.wheels) u.push_back(w.torque);
  return u;
}

SphereEquations derive_sphere(const SphereVehicle& v) {
  SphereEquations eq{v, {}, {}};
  QuasiVelocityProblem pr;
  pr.algebra = so3_algebra(v.omega[0], v.omega[1], v.omega[2]);
  for (const auto& w : v.wheels) {
    pr.internal.push_back(w.rate);
    pr.torques.push_back(w.torque);
  }
  pr.group_forces = {v.gravity_torque[0], v.gravity_torque[1], v.gravity_torque[2]};
  pr.kinetic_energy = v.kinetic_energy;
  pr.constraints = v.constraints;
  eq.qv = derive_quasi_velocity(pr);
  // The fixed vertical seen from the turning body: gammadot = gamma x omega.
  const auto& g = v.gamma;
  const auto& w = v.omega;
  eq.poisson = {g[1] * w[2] - g[2] * w[1], g[2] * w[0] - g[0] * w[2], g[0] * w[1] - g[1] * w[0]};
  return eq;
}

SphereEquations derive_sphere(const Spec& spec) { return derive_sphere(build_sphere_vehicle(sphere_geometry(spec))); }

}  // namespace omnigen
