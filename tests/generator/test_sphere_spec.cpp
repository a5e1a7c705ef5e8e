// The sphere spec (surface: {sphere: ...}): what a good spec parses to, and its error catalogue, each case naming
// the file, line, field and what was expected.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "analysis/controllability.hpp"
#include "spec/sphere_spec.hpp"
#include "spec/spec.hpp"
#include "support/symbolic.hpp"
#include "symbolic/drive.hpp"

using namespace omnigen;

namespace {

// Fig. 8b of Borisov et al. (Sec. 5): three omniwheels inside a sphere, 2h = R. Cases replace one line.
const std::string kSphere =
    "name: fig8b\n"                                                                                          // 1
    "surface: {sphere: {radius: R, side: inside, gravity: 0}}\n"                                             // 2
    "parameters: {R: 0.2, h: 0.1, a: 0.06, b: 0.05, J: 1.5e-3}\n"                                            // 3
    "vehicle: {mass: 0, inertia: [[0.06, 0, 0], [0, 0.05, 0.006], [0, 0.006, 0.04]]}\n"                      // 4
    "wheels:\n"                                                                                              // 5
    "  - {name: w1, position: [a, 0, sqrt((R-h)^2 - a^2)], axle: [-sqrt((R-h)^2 - a^2), 0, a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J}\n"  // 6
    "  - {name: w2, position: [-a, 0, sqrt((R-h)^2 - a^2)], axle: [-sqrt((R-h)^2 - a^2), 0, -a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J}\n"  // 7
    "  - {name: w3, position: [0, b, sqrt((R-h)^2 - b^2)], axle: [0, sqrt((R-h)^2 - b^2), -b], roller_axis: [1, 0, 0], radius: h, inertia_axial: J}\n";  // 8

std::string replace_line(const std::string& text, int line, const std::string& with) {
  std::string out;
  int n = 1;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    out += (n == line ? with : text.substr(start, end - start));
    out += "\n";
    ++n;
    start = end + 1;
  }
  return out;
}

void expect_error(const std::string& text, int line, const std::string& field, const std::string& fragment) {
  try {
    Spec spec = parse_spec_string(text, "sphere.yaml");
    check_controllable(spec, false);  // the stage after reading, as the programs run it
    FAIL("no error for a spec that should be rejected: ", fragment);
  } catch (const UserError& err) {
    INFO(std::string(err.what()));
    CHECK(err.pos().file == "sphere.yaml");
    CHECK(err.pos().line == line);
    CHECK(err.field() == field);
    CHECK(std::string(err.what()).find(fragment) != std::string::npos);
  }
}

double value(const Spec& s, const GiNaC::ex& e) { return evaluate(e, s.parameter_values()); }

}  // namespace

TEST_CASE("a sphere spec parses: unit axles, tangent rollers, Borisov's s_i from the geometry") {
  const Spec s = parse_spec_string(kSphere, "good.yaml");
  REQUIRE(s.on_sphere());
  CHECK(s.wheels.empty());
  REQUIRE(s.sphere().wheels.size() == 3);
  CHECK(s.sphere().inside);
  CHECK(s.sphere().totals);
  CHECK(value(s, s.sphere().gravity.value) == 0);
  for (const auto& w : s.sphere().wheels) {
    double n2 = 0, nr = 0;
    for (int k = 0; k < 3; ++k) {
      n2 += value(s, w.axle[k]) * value(s, w.axle[k]);
      nr += value(s, w.axle[k]) * value(s, w.position[k].value);
    }
    CHECK(n2 == doctest::Approx(1).epsilon(1e-15));
    CHECK(std::abs(nr) < 1e-15);
    // docs/findings.md section 3, item 6: s_i = (n_i x r_i, alpha_i)/R = (R - h)/R = 1/2 for this layout.
    CHECK(value(s, sphere_geometric_s(s.sphere(), w)) == doctest::Approx(0.5).epsilon(1e-14));
  }
  // The drive direction tau = n x u with u = -r/|r| (the local up inside): wheel 1 drives along -e2, so its
  // roller axis e2 is gamma = 180deg from it: cos gamma = -1.
  CHECK(value(s, s.sphere().wheels[0].cos_gamma) == doctest::Approx(-1).epsilon(1e-14));
  // The default gravity is 9.81.
  const Spec s2 = parse_spec_string(replace_line(kSphere, 2, "surface: {sphere: {radius: R, side: inside}}"), "g.yaml");
  CHECK(value(s2, s2.sphere().gravity.value) == doctest::Approx(9.81));
}

TEST_CASE("a sphere wheel given by roller_angle: alpha = cos(gamma) tau + sin(gamma) n, s_i = -(R -+ h) cos(gamma) / R") {
  const Spec s = parse_spec_string(
      replace_line(kSphere, 6, "  - {name: w1, position: [a, 0, sqrt((R-h)^2 - a^2)], axle: [-sqrt((R-h)^2 - a^2), 0, a], roller_angle: 30deg, radius: h, inertia_axial: J}"),
      "angle.yaml");
  const auto& w = s.sphere().wheels[0];
  CHECK(value(s, sphere_geometric_s(s.sphere(), w)) == doctest::Approx(-0.5 * std::cos(M_PI / 6)).epsilon(1e-14));
  double ar = 0;
  for (int k = 0; k < 3; ++k) ar += value(s, w.roller[k]) * value(s, w.position[k].value);
  CHECK(std::abs(ar) < 1e-15);
}

TEST_CASE("a platform with its own inertia and centre of mass, outside the sphere") {
  const std::string t = replace_line(replace_line(replace_line(replace_line(replace_line(kSphere,
      2, "surface: {sphere: {radius: R, side: outside}}"),
      4, "platform: {mass: 3, inertia: [0.1, 0.2, 0.3], com: [0, 0, 0.35]}"),
      6, "  - {name: w1, position: [a, 0, sqrt((R+h)^2 - a^2)], axle: [-sqrt((R+h)^2 - a^2), 0, a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J}"),
      7, "  - {name: w2, position: [-a, 0, sqrt((R+h)^2 - a^2)], axle: [-sqrt((R+h)^2 - a^2), 0, -a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J}"),
      8, "  - {name: w3, position: [0, b, sqrt((R+h)^2 - b^2)], axle: [0, sqrt((R+h)^2 - b^2), -b], roller_axis: [1, 0, 0], radius: h, inertia_axial: J}");
  const Spec s = parse_spec_string(t, "outside.yaml");
  CHECK_FALSE(s.sphere().inside);
  CHECK_FALSE(s.sphere().totals);
  CHECK(value(s, s.sphere().inertia[1][1].value) == doctest::Approx(0.2));
  CHECK(value(s, s.sphere().inertia[0][1].value) == 0);
  // Outside, s_i = -(n_i x r_i, alpha_i)/R = -(R + h)/R.
  CHECK(value(s, sphere_geometric_s(s.sphere(), s.sphere().wheels[0])) == doctest::Approx(-1.5).epsilon(1e-14));
}

TEST_CASE("sphere spec error catalogue") {
  SUBCASE("wheel centre not at distance R - h") {
    expect_error(replace_line(kSphere, 6, "  - {name: w1, position: [a, 0, 0.1], axle: [-0.1, 0, a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J}"),
                 6, "wheels[0].position", "must be at distance R - h = 0.1");
  }
  SUBCASE("wheel centre not at distance R + h outside") {
    expect_error(replace_line(kSphere, 2, "surface: {sphere: {radius: R, side: outside}}"), 6, "wheels[0].position", "R + h = 0.3");
  }
  SUBCASE("axle not tangent") {
    expect_error(replace_line(kSphere, 6, "  - {name: w1, position: [a, 0, sqrt((R-h)^2 - a^2)], axle: [0, 0, 1], roller_axis: [0, 1, 0], radius: h, inertia_axial: J}"),
                 6, "wheels[0].axle", "must be tangent to the sphere");
  }
  SUBCASE("roller axis not tangent") {
    expect_error(replace_line(kSphere, 6, "  - {name: w1, position: [a, 0, sqrt((R-h)^2 - a^2)], axle: [-sqrt((R-h)^2 - a^2), 0, a], roller_axis: [1, 0, 0], radius: h, inertia_axial: J}"),
                 6, "wheels[0].roller_axis", "roller axis must be tangent");
  }
  SUBCASE("s_i = 0: roller axis along the axle") {
    expect_error(replace_line(kSphere, 6, "  - {name: w1, position: [a, 0, sqrt((R-h)^2 - a^2)], axle: [-sqrt((R-h)^2 - a^2), 0, a], roller_axis: [-sqrt((R-h)^2 - a^2), 0, a], radius: h, inertia_axial: J}"),
                 6, "wheels[0].roller_axis", "s_i = (n_i x r_i, alpha_i)/R = 0");
  }
  SUBCASE("s_i = 0: roller angle 90deg") {
    expect_error(replace_line(kSphere, 6, "  - {name: w1, position: [a, 0, sqrt((R-h)^2 - a^2)], axle: [-sqrt((R-h)^2 - a^2), 0, a], roller_angle: 90deg, radius: h, inertia_axial: J}"),
                 6, "wheels[0].roller_angle", "s_i = (n_i x r_i, alpha_i)/R = 0");
  }
  SUBCASE("s override of 0") {
    expect_error(replace_line(kSphere, 6, "  - {name: w1, position: [a, 0, sqrt((R-h)^2 - a^2)], axle: [-sqrt((R-h)^2 - a^2), 0, a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J, s: 0}"),
                 6, "wheels[0].s", "non-zero s_i");
  }
  SUBCASE("wheel as large as the sphere") {
    expect_error(replace_line(kSphere, 3, "parameters: {R: 0.2, h: 0.2, a: 0.06, b: 0.05, J: 1.5e-3}"), 6, "wheels[0].radius", "needs radius h < R");
  }
  SUBCASE("unknown side") { expect_error(replace_line(kSphere, 2, "surface: {sphere: {radius: R, side: above}}"), 2, "surface.sphere.side", "expected 'inside'"); }
  SUBCASE("unknown orientation") {
    expect_error(replace_line(kSphere, 2, "surface: {sphere: {radius: R, side: inside, orientation: euler}}"), 2, "surface.sphere.orientation", "expected 'quaternion'");
  }
  SUBCASE("missing side") { expect_error(replace_line(kSphere, 2, "surface: {sphere: {radius: R}}"), 2, "surface.sphere.side", "missing required field 'side'"); }
  SUBCASE("sphere radius not positive") {
    expect_error(replace_line(kSphere, 2, "surface: {sphere: {radius: -R, side: inside}}"), 2, "surface.sphere.radius", "positive");
  }
  SUBCASE("unknown key in the sphere mapping") {
    expect_error(replace_line(kSphere, 2, "surface: {sphere: {radius: R, side: inside, gravty: 0}}"), 2, "surface.sphere.gravty", "did you mean 'gravity'?");
  }
  SUBCASE("both platform and vehicle") {
    expect_error(replace_line(kSphere, 4, "vehicle: {mass: 0, inertia: [1, 1, 1]}\nplatform: {mass: 0, inertia: [1, 1, 1]}"), 4, "vehicle", "not both");
  }
  SUBCASE("neither platform nor vehicle") { expect_error(replace_line(kSphere, 4, ""), 1, "platform", "missing required field 'platform'"); }
  SUBCASE("inertia not symmetric") {
    expect_error(replace_line(kSphere, 4, "vehicle: {mass: 0, inertia: [[0.06, 0, 0], [0, 0.05, 0.006], [0, 0.007, 0.04]]}"), 4,
                 "vehicle.inertia[2][1]", "must be symmetric");
  }
  SUBCASE("inertia of the wrong shape") {
    expect_error(replace_line(kSphere, 4, "vehicle: {mass: 0, inertia: [[0.06, 0], [0, 0.05], [0, 0.04]]}"), 4, "vehicle.inertia", "symmetric 3x3");
  }
  SUBCASE("negative mass") { expect_error(replace_line(kSphere, 4, "vehicle: {mass: -1, inertia: [1, 1, 1]}"), 4, "vehicle.mass", "non-negative"); }
  SUBCASE("position of two numbers") {
    expect_error(replace_line(kSphere, 6, "  - {name: w1, position: [a, 0], axle: [0, 1, 0], radius: h, inertia_axial: J}"),
                 6, "wheels[0].position", "three numbers");
  }
  SUBCASE("plane keys in a sphere wheel") {
    expect_error(replace_line(kSphere, 6, "  - {name: w1, position: [a, 0, 0.08], drive_angle: 0, radius: h, inertia_axial: J}"),
                 6, "wheels[0].drive_angle", "unknown key");
  }
  SUBCASE("uncontrollable: two wheels") {
    expect_error(replace_line(kSphere, 8, ""), 6, "wheels", "span rank 2 < 3");
  }
}

TEST_CASE("an s override that differs from the geometry is a warning") {
  const Spec s = parse_spec_string(
      replace_line(kSphere, 6, "  - {name: w1, position: [a, 0, sqrt((R-h)^2 - a^2)], axle: [-sqrt((R-h)^2 - a^2), 0, a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J, s: 1}"),
      "s1.yaml");
  REQUIRE(s.warnings.size() == 1);
  CHECK(s.warnings[0].find("not physical") != std::string::npos);
  CHECK(s.sphere().wheels[0].s_given);
}

// ---- friction and actuators on sphere wheels (issue 18): the plane's keys, the plane's law ----

namespace {

// Wheel w1 (line 6) with extra keys inside its mapping.
std::string w1_with(const std::string& extra) {
  std::string line = "  - {name: w1, position: [a, 0, sqrt((R-h)^2 - a^2)], axle: [-sqrt((R-h)^2 - a^2), 0, a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J";
  return replace_line(kSphere, 6, line + extra + "}");
}

// The error's text starts with file:line:column, the column where `at` begins on line 6.
void expect_error_at(const std::string& extra, const std::string& at, const std::string& field, const std::string& fragment) {
  const std::string text = w1_with(extra);
  size_t start = 0;
  for (int n = 1; n < 6; ++n) start = text.find('\n', start) + 1;
  const size_t column = text.find(at, start) - start + 1;
  try {
    Spec spec = parse_spec_string(text, "sphere.yaml");
    check_controllable(spec, false);  // the stage after reading, as the programs run it
    FAIL("no error for a spec that should be rejected: ", fragment);
  } catch (const UserError& err) {
    const std::string what = err.what();
    INFO(what);
    CHECK(what.rfind("sphere.yaml:6:" + std::to_string(column) + ": error: field '" + field + "': ", 0) == 0);
    CHECK(what.find(fragment) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("sphere wheels take the plane's friction and actuator keys and give the plane's law") {
  const std::string extra = ", friction: {viscous: 0.003, coulomb: 0.001, eps: 0.05}, actuator: {type: pwm, torque_constant: 0.02, "
                            "resistance: 2.5, gear_ratio: 16, supply_voltage: 12}";
  const Spec s = parse_spec_string(w1_with(extra), "drive.yaml");
  const SphereWheelSpec& w = s.sphere().wheels[0];
  CHECK(w.friction.present);
  CHECK(w.actuator.type == "pwm");
  const AxleTorqueLaw law = axle_torque_law(w);
  CHECK(law.input_name == "pwm_w1");
  CHECK_FALSE(law.plain);
  // DC motor with PWM: tau = N k (V_s pwm - N k rate) / R - b rate - c tanh(rate / eps).
  const double N = 16, k = 0.02, R = 2.5, Vs = 12;
  CHECK(value(s, law.gain) == doctest::Approx(N * k * Vs / R).epsilon(1e-15));
  CHECK(value(s, law.damping) == doctest::Approx(0.003 + N * N * k * k / R).epsilon(1e-15));
  CHECK(value(s, law.coulomb) == doctest::Approx(0.001).epsilon(1e-15));
  CHECK(value(s, law.eps) == doctest::Approx(0.05).epsilon(1e-15));
  // The same keys on a plane wheel give the same law (one drive model for both surfaces).
  const Spec plane = parse_spec_string(
      "name: p\nplatform: {mass: 1, inertia: 0.1}\nwheels:\n"
      "  - {name: w1, position: [0.2, 0], drive_angle: 90deg, radius: 0.05, inertia_axial: 1e-4" + extra + "}\n"
      "  - {name: w2, position: [-0.1, 0.17], drive_angle: 210deg, radius: 0.05, inertia_axial: 1e-4}\n"
      "  - {name: w3, position: [-0.1, -0.17], drive_angle: 330deg, radius: 0.05, inertia_axial: 1e-4}\n",
      "plane.yaml");
  const AxleTorqueLaw pl = axle_torque_law(plane.wheels[0]);
  CHECK(pl.input_name == law.input_name);
  CHECK(pl.unit == law.unit);
  CHECK(test::sym_equal(pl.gain, law.gain));
  CHECK(test::sym_equal(pl.damping, law.damping));
  // Without the keys: torque input, no friction.
  const AxleTorqueLaw plain = axle_torque_law(parse_spec_string(kSphere, "good.yaml").sphere().wheels[1]);
  CHECK(plain.plain);
  CHECK(plain.input_name == "tau_w2");
}

TEST_CASE("bad friction and actuator keys on a sphere wheel name file:line:column, the field and what was expected") {
  expect_error_at(", friction: {viscus: 0.1}", "viscus", "wheels[0].friction.viscus", "unknown key 'viscus'; did you mean 'viscous'?");
  expect_error_at(", friction: {viscous: -0.1}", "-0.1", "wheels[0].friction.viscous", "expected a non-negative value, got -0.1");
  expect_error_at(", friction: {eps: 0}", "0}", "wheels[0].friction.eps", "expected a positive value, got 0");
  expect_error_at(", friction: 0.1", "0.1", "wheels[0].friction", "expected a mapping with keys viscous, coulomb, eps");
  expect_error_at(", actuator: {type: hydraulic}", "hydraulic", "wheels[0].actuator.type", "expected one of torque, current, voltage, pwm");
  expect_error_at(", actuator: {type: current, torque_constant: 0.02, resistance: 2.5}", "2.5}", "wheels[0].actuator.resistance",
                  "'resistance' is not used by a 'current' actuator");
  expect_error_at(", actuator: {type: voltage, torque_constant: 0.02}", "{type: voltage", "wheels[0].actuator.resistance",
                  "missing required field 'resistance' for a 'voltage' actuator");
  expect_error_at(", actuator: {type: current, torque_constant: kq}", "kq", "wheels[0].actuator.torque_constant", "undefined parameter 'kq'");
  expect_error_at(", actuatr: {type: current}", "actuatr", "wheels[0].actuatr", "did you mean 'actuator'?");
}

// ---- a wheel's friction coefficient mu (docs/contact.md): the plane's key, the plane's errors ----

TEST_CASE("sphere wheels take mu as plane wheels do") {
  const Spec s = parse_spec_string(w1_with(", mu: 0.6"), "mu.yaml");
  CHECK(s.sphere().wheels[0].mu_given);
  CHECK(test::sym_equal(s.sphere().wheels[0].mu.value, GiNaC::numeric(3, 5)));
  CHECK_FALSE(s.sphere().wheels[1].mu_given);
  CHECK_FALSE(parse_spec_string(kSphere, "good.yaml").sphere().wheels[0].mu_given);
}

TEST_CASE("bad mu on a sphere wheel names file:line:column, the field and what was expected") {
  expect_error_at(", mu: 0", "0}", "wheels[0].mu", "expected a positive value, got 0");
  expect_error_at(", mu: -0.5", "-0.5", "wheels[0].mu", "expected a positive value, got -0.5");
  expect_error_at(", mu: muw", "muw", "wheels[0].mu", "undefined parameter 'muw'");
  expect_error_at(", mu: [0.5]", "[0.5]", "wheels[0].mu", "expected a number");
  expect_error_at(", muu: 0.5", "muu", "wheels[0].muu", "did you mean 'mu'?");
}

TEST_CASE("with mu, contact directions in one plane through the centre are an error (the loads are undetermined)") {
  // Three wheels on the great circle z = 0 (rho_i = r_i x alpha_i still span R^3 through tilted rollers).
  const std::string ring =
      "name: ring\n"
      "surface: {sphere: {radius: 0.2, side: inside, gravity: 9.81}}\n"
      "parameters: {J: 1.5e-3}\n"
      "vehicle: {mass: 1, inertia: [0.05, 0.05, 0.05]}\n"
      "wheels:\n"
      "  - {name: w1, position: [0.1, 0, 0], axle: [0, 0, 1], roller_angle: 30deg, radius: 0.1, inertia_axial: J}\n"
      "  - {name: w2, position: [-0.05, 0.0866025403784439, 0], axle: [0, 0, 1], roller_angle: 30deg, radius: 0.1, inertia_axial: J}\n"
      "  - {name: w3, position: [-0.05, -0.0866025403784439, 0], axle: [0.866025403784439, -0.5, 1], roller_angle: -20deg, radius: 0.1, inertia_axial: J}\n";
  // Without mu the layout derives (its normal loads are not asked for), as on the plane.
  CHECK_NOTHROW(parse_spec_string(ring, "ring.yaml"));
  const std::string with_mu = replace_line(ring, 6, "  - {name: w1, position: [0.1, 0, 0], axle: [0, 0, 1], roller_angle: 30deg, radius: 0.1, inertia_axial: J, mu: 0.5}");
  expect_error(with_mu, 6, "wheels", "lie in one plane through the sphere's centre");
}

TEST_CASE("body friction on a sphere: vehicle.friction and platform.friction take the plane's keys, defaults and units") {
  const std::string I = "inertia: [[0.06, 0, 0], [0, 0.05, 0.006], [0, 0.006, 0.04]]";
  CHECK_FALSE(parse_spec_string(kSphere, "good.yaml").sphere().friction.present);
  const std::string params = "parameters: {R: 0.2, h: 0.1, a: 0.06, b: 0.05, J: 1.5e-3, F: {value: 3, unit: N}, v0: {value: 20, unit: mm/s}}";
  const Spec s = parse_spec_string(
      replace_line(replace_line(kSphere, 3, params), 4, "vehicle: {mass: 2, com: [0, 0, -0.05], " + I + ", friction: {coulomb: F, eps: v0, yaw_viscous: 0.1}}"),
      "good.yaml");
  const BodyFrictionSpec& f = s.sphere().friction;
  CHECK(f.present);
  CHECK(value(s, f.coulomb.value) == 3);
  CHECK(value(s, f.viscous.value) == 0);
  CHECK(value(s, f.yaw_coulomb.value) == 0);
  CHECK(value(s, f.yaw_viscous.value) == doctest::Approx(0.1).epsilon(1e-15));
  CHECK(value(s, f.eps.value) == doctest::Approx(0.02).epsilon(1e-15));       // 20 mm/s in SI
  CHECK(value(s, f.eps_yaw.value) == doctest::Approx(0.01).epsilon(1e-15));   // the default
  const Spec p = parse_spec_string(
      replace_line(kSphere, 4, "platform: {mass: 2, com: [0.01, 0, 0.05], inertia: [0.01, 0.02, 0.03], friction: {viscous: 1.5}}"), "good.yaml");
  CHECK(p.sphere().friction.present);
  CHECK(value(p, p.sphere().friction.viscous.value) == 1.5);
}

TEST_CASE("bad body friction on a sphere names file:line:column, the field and what was expected") {
  const std::string I = "inertia: [[0.06, 0, 0], [0, 0.05, 0.006], [0, 0.006, 0.04]]";
  const std::string params = "parameters: {R: 0.2, h: 0.1, a: 0.06, b: 0.05, J: 1.5e-3, Mt: {value: 1, unit: N m}}";
  const std::string text = replace_line(kSphere, 3, params);
  auto vehicle = [&](const std::string& rest) { return replace_line(text, 4, "vehicle: {mass: 2, com: [0, 0, -0.05], " + I + ", " + rest + "}"); };
  expect_error(vehicle("friction: 0.1"), 4, "vehicle.friction", "expected a mapping with keys coulomb, viscous, yaw_coulomb");
  expect_error(vehicle("friction: {colomb: 1}"), 4, "vehicle.friction.colomb", "did you mean 'coulomb'?");
  expect_error(vehicle("friction: {viscous: -2}"), 4, "vehicle.friction.viscous", "expected a non-negative value");
  expect_error(vehicle("friction: {eps: 0}"), 4, "vehicle.friction.eps", "expected a positive value, got 0");
  // The body's Coulomb term is a force (the axle's a torque), as on the plane, under vehicle as under platform.
  expect_error(vehicle("friction: {coulomb: Mt}"), 4, "vehicle.friction.coulomb", "expected a force");
  expect_error(replace_line(text, 4, "platform: {mass: 2, com: [0, 0, 0.05], inertia: [0.01, 0.02, 0.03], friction: {coulomb: Mt}}"), 4,
               "platform.friction.coulomb", "expected a force");
  // The force acts at the centre of mass and the moment turns about the radius through it: both must exist.
  expect_error(replace_line(text, 4, "vehicle: {mass: 2, " + I + ", friction: {coulomb: 1}}"), 4, "vehicle.friction",
               "the centre of mass is at the sphere's centre");
  expect_error(replace_line(text, 4, "vehicle: {mass: 0, com: [0, 0, -0.05], " + I + ", friction: {coulomb: 1}}"), 4, "vehicle.friction",
               "its total mass is 0; expected a positive mass");
}
