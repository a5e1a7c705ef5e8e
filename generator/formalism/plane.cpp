#include "formalism/plane.hpp"

namespace omnigen {

using GiNaC::ex;

std::vector<ex> PlaneEquations::state() const {
  return {vehicle.x, vehicle.y, vehicle.phi, vehicle.v1, vehicle.v2, vehicle.omega};
}

std::vector<ex> PlaneEquations::inputs() const {
  std::vector<ex> u;
  for (const auto& w : vehicle.wheels) u.push_back(w.torque);
  return u;
}

PlaneEquations derive_plane(const Spec& spec) {
  PlaneEquations eq{build_vehicle(spec), {}, {}};
  const Vehicle& v = eq.vehicle;
  QuasiVelocityProblem pr;
  pr.algebra = se2_algebra(v.v1, v.v2, v.omega);
  for (const auto& w : v.wheels) {
    pr.internal.push_back(w.rate);
    pr.torques.push_back(w.torque);
  }
  pr.kinetic_energy = v.kinetic_energy;
  pr.constraints = v.constraints;
  eq.qv = derive_quasi_velocity(pr);
  // Body velocities to world: (xdot, ydot) = R(phi) v.
  eq.kinematics = {v.v1 * GiNaC::cos(v.phi) - v.v2 * GiNaC::sin(v.phi),
                   v.v1 * GiNaC::sin(v.phi) + v.v2 * GiNaC::cos(v.phi), v.omega};
  return eq;
}

}  // namespace omnigen
