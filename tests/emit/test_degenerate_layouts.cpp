// Layouts the generator accepts but for which some routines have no meaning: an uncontrollable layout (derived
// with --allow-uncontrollable) has no inverse_dynamics, since G G^T is singular and no torques realise an
// arbitrary body acceleration; a layout whose normal loads are undetermined (plane: wheel centres on one line;
// sphere: contact directions in one plane through the centre, e.g. two wheels) has no normal_loads. Such headers
// are emitted without those routines (null in the model table) instead of dividing by a zero determinant.
#include <doctest/doctest.h>

#include <string>

#include "analysis/controllability.hpp"
#include "generate.hpp"
#include "spec/spec.hpp"

using namespace omnigen;

namespace {

bool has_routine(const Generated& g, const std::string& name) {
  for (const auto& r : g.model.routines)
    if (r.name == name) return true;
  return false;
}

Generated derive(const std::string& text, bool allow_uncontrollable) {
  Spec spec = parse_spec_string(text, "case.yaml");
  check_controllable(spec, allow_uncontrollable);
  return generate(spec);
}

// Two wheels of Borisov's Fig. 8b (inside a sphere of radius 0.2, wheel radius 0.1, 2h = R): the torques act
// through rho_1, rho_2 only (rank 2), and the two contact directions span a plane.
const std::string kSphereTwo =
    "name: sphere_two\n"
    "surface: {sphere: {radius: 0.2, side: inside, gravity: 0}}\n"
    "vehicle: {mass: 0, inertia: [[0.06, 0, 0], [0, 0.05, 0.006], [0, 0.006, 0.04]], com: [0, 0, 0]}\n"
    "wheels:\n"
    "  - {name: w1, position: [0.06, 0, sqrt(0.1^2 - 0.06^2)], axle: [-sqrt(0.1^2 - 0.06^2), 0, 0.06], roller_axis: [0, 1, 0], radius: 0.1, inertia_axial: 1.5e-3}\n"
    "  - {name: w2, position: [-0.06, 0, sqrt(0.1^2 - 0.06^2)], axle: [-sqrt(0.1^2 - 0.06^2), 0, -0.06], roller_axis: [0, 1, 0], radius: 0.1, inertia_axial: 1.5e-3}\n";

// A third wheel of Fig. 8b makes it controllable, with determined loads.
const std::string kSphereThree =
    kSphereTwo +
    "  - {name: w3, position: [0, 0.05, sqrt(0.1^2 - 0.05^2)], axle: [0, sqrt(0.1^2 - 0.05^2), -0.05], roller_axis: [1, 0, 0], radius: 0.1, inertia_axial: 1.5e-3}\n";

std::string plane(const std::string& wheels) {
  return "name: plane_case\nsurface: plane\nplatform: {mass: 4, inertia: 0.1, com: [0, 0]}\nwheels:\n" + wheels;
}

}  // namespace

TEST_CASE("an uncontrollable sphere layout derives without inverse_dynamics and normal_loads") {
  const Generated three = derive(kSphereThree, false);
  CHECK(has_routine(three, "inverse_dynamics"));
  CHECK(has_routine(three, "normal_loads"));
  // Without the flag the two-wheel layout is refused; with it, it derives (before: division by zero).
  CHECK_THROWS_AS(derive(kSphereTwo, false), UserError);
  const Generated two = derive(kSphereTwo, true);
  CHECK_FALSE(has_routine(two, "inverse_dynamics"));
  CHECK_FALSE(has_routine(two, "normal_loads"));
  CHECK(has_routine(two, "rhs"));
  CHECK(has_routine(two, "contact_forces"));
  // The model table says so: null pointers in the places of the missing routines.
  CHECK(two.header.find("&inverse_dynamics<double>") == std::string::npos);
  CHECK(two.header.find("&normal_loads<double>") == std::string::npos);
  CHECK(three.header.find("&inverse_dynamics<double>") != std::string::npos);
  // A library caller that skips check_controllable: fewer than three wheels never get an inverse_dynamics.
  CHECK_FALSE(has_routine(generate(parse_spec_string(kSphereTwo, "case.yaml")), "inverse_dynamics"));
}

TEST_CASE("a plane layout: all rollers parallel (uncontrollable), wheel centres on one line (loads undetermined)") {
  // All roller axes along x: G has rank 2 (no torque drives the body sideways).
  const Generated parallel = derive(plane("  - {name: a, position: [0.2, 0], drive_angle: 0, radius: 0.05, inertia_axial: 4e-4}\n"
                                          "  - {name: b, position: [0, 0.2], drive_angle: 0, radius: 0.05, inertia_axial: 4e-4}\n"
                                          "  - {name: c, position: [0, -0.2], drive_angle: 0, radius: 0.05, inertia_axial: 4e-4}\n"),
                                    true);
  CHECK_FALSE(has_routine(parallel, "inverse_dynamics"));
  CHECK(has_routine(parallel, "normal_loads"));  // its centres span the plane
  CHECK(has_routine(parallel, "regressor"));
  // Centres on the x axis, controllable: derives, with inverse_dynamics and without normal_loads.
  const Generated line = derive(plane("  - {name: a, position: [0.2, 0], drive_angle: 0, radius: 0.05, inertia_axial: 4e-4}\n"
                                      "  - {name: b, position: [0, 0], drive_angle: 90deg, radius: 0.05, inertia_axial: 4e-4}\n"
                                      "  - {name: c, position: [-0.2, 0], drive_angle: 90deg, roller_angle: 45deg, radius: 0.05, inertia_axial: 4e-4}\n"),
                                false);
  CHECK(has_routine(line, "inverse_dynamics"));
  CHECK_FALSE(has_routine(line, "normal_loads"));
  CHECK(has_routine(line, "contact_forces"));
}
