// The sphere spec (surface: {sphere: {...}}): its own top-level keys, wheels in 3-D and validation.
//
//   surface: {sphere: {radius: R, side: inside|outside, gravity: g}}   # gravity default 9.81
//   platform: {mass: m0, inertia: [[..], [..], [..]] | [I1, I2, I3], com: [x, y, z]}  # about its own CoM
//   vehicle:  {mass: m, inertia: ..., com: r0}      # or: totals of the whole vehicle about the sphere's centre
//   (either with friction: {coulomb, viscous, yaw_coulomb, yaw_viscous, eps, eps_yaw}: the plane's body friction)
//   wheels:
//     - {name: w1, position: [x, y, z], axle: [nx, ny, nz], roller_axis: [ax, ay, az] | roller_angle: gamma,
//        radius: h, inertia_axial: J, mass: 0, inertia_diametral: 0, s: <override of Borisov's s_i>,
//        friction: {...}, actuator: {...}}     # the plane's keys and meaning (FieldReader::read_friction/_actuator)
#pragma once

#include <functional>

#include "spec/fields.hpp"
#include "spec/spec.hpp"

namespace omnigen {

// Reads everything of a sphere spec but the parameters (read_parameters does those, so that the plane and the
// sphere share one parameter reader), then validates. Throws UserError.
void read_sphere_spec(const spec_detail::FieldReader& reader, const YAML::Node& root, Spec& spec,
                      const std::function<void()>& read_parameters);

// Borisov's s_i = sigma (n_i x r_i, alpha_i) / R (sigma = +1 inside, -1 outside; Sec. 5 defines it for the inside)
// from the geometry, as an expression; the spec's `s` overrides it in the model.
GiNaC::ex sphere_geometric_s(const SphereSpec& sphere, const SphereWheelSpec& w);

}  // namespace omnigen
