// Spec keys for axle friction and actuators (wheels[i].friction, wheels[i].actuator): what they parse to and
// each bad value's error (file, line, field, what was expected).
#include <doctest/doctest.h>

#include <string>

#include "spec/spec.hpp"
#include "support/symbolic.hpp"
#include "symbolic/drive.hpp"
#include "symbolic/symbols.hpp"

using namespace omnigen;

namespace {

// Line 8 (wheel a) is replaced by each case.
const std::string kHead =
    "name: kiwi\n"                                                                  // 1
    "parameters:\n"                                                                 // 2
    "  r: 0.05\n"                                                                   // 3
    "  L: 0.2\n"                                                                    // 4
    "  b: 0.002\n"                                                                  // 5
    "  kt: 0.02\n"                                                                  // 6
    "platform: {mass: 4, inertia: 0.1}\n"                                           // 7
    "wheels:\n";                                                                    // 8
const std::string kA = "  - {name: a, position: [L, 0], drive_angle: 90deg, radius: r, inertia_axial: 4e-4";
const std::string kRest =
    "  - {name: b1, position: [-L/2, L*sqrt(3)/2], drive_angle: 210deg, radius: r, inertia_axial: 4e-4}\n"
    "  - {name: c1, position: [-L/2, -L*sqrt(3)/2], drive_angle: 330deg, radius: r, inertia_axial: 4e-4}\n";

std::string with_a(const std::string& extra) { return kHead + kA + extra + "}\n" + kRest; }

void expect_error(const std::string& text, const std::string& field, const std::string& fragment, int line = 9) {
  try {
    parse_spec_string(text, "case.yaml");
    FAIL("no error for a spec that should be rejected: ", fragment);
  } catch (const UserError& err) {
    INFO(std::string(err.what()));
    CHECK(err.pos().file == "case.yaml");
    CHECK(err.pos().line == line);
    CHECK(err.field() == field);
    CHECK(std::string(err.what()).find(fragment) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("a spec without friction and actuator keys has torque inputs and no friction") {
  const Spec s = parse_spec_string(with_a(""), "good.yaml");
  const AxleTorqueLaw law = axle_torque_law(s.wheels[0]);
  CHECK(law.plain);
  CHECK(law.input_name == "tau_a");
  CHECK(test::sym_equal(law.gain, 1));
  CHECK(test::sym_equal(law.damping, 0));
}

TEST_CASE("friction and actuator laws: eps default 0.01 rad/s; DC motor torque N k (V - N k rate) / R") {
  const Spec s = parse_spec_string(
      with_a(", friction: {viscous: b, coulomb: 0.01}, actuator: {type: pwm, torque_constant: kt, resistance: 2, "
             "gear_ratio: 16, supply_voltage: 12}"),
      "good.yaml");
  const AxleTorqueLaw law = axle_torque_law(s.wheels[0]);
  CHECK_FALSE(law.plain);
  CHECK(law.input_name == "pwm_a");
  CHECK(test::sym_equal(law.eps, GiNaC::numeric(1, 100)));
  CHECK(test::sym_equal(law.coulomb, GiNaC::numeric(1, 100)));
  // tau = N k / R (V_s pwm - N k rate) - b rate: gain N k V_s / R, damping b + N^2 k^2 / R.
  const GiNaC::ex kt = sym("kt"), b = sym("b");
  CHECK(test::sym_equal(law.gain, 16 * kt * 12 / 2));
  CHECK(test::sym_equal(law.damping, b + 256 * kt * kt / 2));
  const Spec c = parse_spec_string(with_a(", actuator: {type: current, torque_constant: kt, gear_ratio: 16}"), "c.yaml");
  CHECK(axle_torque_law(c.wheels[0]).input_name == "current_a");
  CHECK(test::sym_equal(axle_torque_law(c.wheels[0]).gain, 16 * kt));
  CHECK(test::sym_equal(axle_torque_law(c.wheels[0]).damping, 0));
}

TEST_CASE("bad friction and actuator values are errors naming the field") {
  expect_error(with_a(", friction: {viscous: -0.1}"), "wheels[0].friction.viscous", "expected a non-negative value, got -0.1");
  expect_error(with_a(", friction: {coulomb: -1}"), "wheels[0].friction.coulomb", "expected a non-negative value");
  expect_error(with_a(", friction: {eps: 0}"), "wheels[0].friction.eps", "expected a positive value, got 0");
  expect_error(with_a(", friction: {viscus: 0.1}"), "wheels[0].friction.viscus", "did you mean 'viscous'?");
  expect_error(with_a(", friction: 0.1"), "wheels[0].friction", "expected a mapping with keys viscous, coulomb, eps");
  expect_error(with_a(", actuator: {type: hydraulic}"), "wheels[0].actuator.type", "expected one of torque, current, voltage, pwm");
  expect_error(with_a(", actuator: {type: voltage, torque_constant: kt}"), "wheels[0].actuator.resistance",
               "missing required field 'resistance' for a 'voltage' actuator");
  expect_error(with_a(", actuator: {type: current, torque_constant: kt, resistance: 2}"), "wheels[0].actuator.resistance",
               "'resistance' is not used by a 'current' actuator (it uses: torque_constant, gear_ratio)");
  expect_error(with_a(", actuator: {type: voltage, torque_constant: kt, resistance: 0}"), "wheels[0].actuator.resistance",
               "expected a positive value, got 0");
  expect_error(with_a(", actuator: {type: pwm, torque_constant: kt, resistance: 2}"), "wheels[0].actuator.supply_voltage",
               "missing required field 'supply_voltage'");
  expect_error(with_a(", actuator: {type: current, torque_constant: -kt}"), "wheels[0].actuator.torque_constant",
               "expected a positive value");
  expect_error(with_a(", actuator: {type: current, torque_constant: kq}"), "wheels[0].actuator.torque_constant",
               "undefined parameter 'kq'");
  // The input names are reserved as parameter names.
  std::string reserved = with_a("");
  reserved.replace(reserved.find("  b: 0.002"), 10, "  pwm_a: 1");
  expect_error(reserved, "parameters.pwm_a", "'pwm_a' is reserved", 5);
}
