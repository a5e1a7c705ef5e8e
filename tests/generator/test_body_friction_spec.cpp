// The spec's body friction (platform.friction): what it parses to (defaults, units converted) and each bad value's
// error (file, line, column, field, what was expected).
#include <doctest/doctest.h>

#include <string>

#include "spec/spec.hpp"
#include "symbolic/symbols.hpp"

using namespace omnigen;

namespace {

// Line 8 (the platform) is replaced by each case.
const std::string kHead =
    "name: kiwi\n"                                                 // 1
    "parameters:\n"                                                // 2
    "  r: 0.05\n"                                                  // 3
    "  L: 0.2\n"                                                   // 4
    "  F: {value: 40, unit: N}\n"                                  // 5
    "  v0: {value: 5, unit: mm/s}\n"                               // 6
    "  Mt: {value: 1, unit: N m}\n";                               // 7
const std::string kWheels =
    "wheels:\n"
    "  - {name: a, position: [L, 0], drive_angle: 90deg, radius: r, inertia_axial: 4e-4}\n"
    "  - {name: b1, position: [-L/2, L*sqrt(3)/2], drive_angle: 210deg, radius: r, inertia_axial: 4e-4}\n"
    "  - {name: c1, position: [-L/2, -L*sqrt(3)/2], drive_angle: 330deg, radius: r, inertia_axial: 4e-4}\n";

std::string with_platform(const std::string& platform) { return kHead + platform + "\n" + kWheels; }

void expect_error(const std::string& platform, const std::string& field, const std::string& fragment, int column) {
  try {
    parse_spec_string(with_platform(platform), "case.yaml");
    FAIL("no error for a spec that should be rejected: ", fragment);
  } catch (const UserError& err) {
    INFO(std::string(err.what()));
    CHECK(err.pos().file == "case.yaml");
    CHECK(err.pos().line == 8);
    CHECK(err.pos().column == column);
    CHECK(err.field() == field);
    CHECK(std::string(err.what()).find(fragment) != std::string::npos);
  }
}

double value(const Quantity& q, const Spec& s) { return evaluate(q.value, s.parameter_values()); }

}  // namespace

TEST_CASE("platform.friction: absent, defaults, parameters and units") {
  const Spec none = parse_spec_string(with_platform("platform: {mass: 4, inertia: 0.1}"), "case.yaml");
  CHECK_FALSE(none.platform.friction.present);
  const Spec s = parse_spec_string(with_platform("platform: {mass: 4, inertia: 0.1, friction: {coulomb: F, yaw_viscous: 0.02, eps: v0}}"), "case.yaml");
  const BodyFrictionSpec& f = s.platform.friction;
  CHECK(f.present);
  CHECK(value(f.coulomb, s) == 40);
  CHECK(value(f.viscous, s) == 0);
  CHECK(value(f.yaw_coulomb, s) == 0);
  CHECK(value(f.yaw_viscous, s) == doctest::Approx(0.02).epsilon(1e-15));
  CHECK(value(f.eps, s) == doctest::Approx(0.005).epsilon(1e-15));  // 5 mm/s in SI
  CHECK(f.eps.value == sym("v0"));
  CHECK(value(f.eps_yaw, s) == doctest::Approx(0.01).epsilon(1e-15));  // the default
  const Spec all = parse_spec_string(
      with_platform("platform: {mass: 4, inertia: 0.1, friction: {coulomb: 2*F, viscous: 3, yaw_coulomb: Mt, yaw_viscous: 0, eps: 0.1, eps_yaw: 0.2}}"),
      "case.yaml");
  CHECK(value(all.platform.friction.coulomb, all) == 80);
  CHECK(value(all.platform.friction.viscous, all) == 3);
  CHECK(value(all.platform.friction.yaw_coulomb, all) == 1);
  CHECK(value(all.platform.friction.eps_yaw, all) == doctest::Approx(0.2).epsilon(1e-15));
}

TEST_CASE("platform.friction: bad values are errors naming file, line, column and field") {
  // platform: {mass: 4, inertia: 0.1, friction: ...}: the friction mapping starts at column 45.
  const std::string p = "platform: {mass: 4, inertia: 0.1, friction: ";
  expect_error(p + "0.1}", "platform.friction", "expected a mapping with keys coulomb, viscous, yaw_coulomb", 45);
  expect_error(p + "{colomb: 1}}", "platform.friction.colomb", "did you mean 'coulomb'?", 46);
  expect_error(p + "{coulomb: -1}}", "platform.friction.coulomb", "expected a non-negative value, got -1", 55);
  expect_error(p + "{viscous: -2}}", "platform.friction.viscous", "expected a non-negative value", 55);
  expect_error(p + "{yaw_coulomb: -1}}", "platform.friction.yaw_coulomb", "expected a non-negative value", 59);
  expect_error(p + "{yaw_viscous: -1}}", "platform.friction.yaw_viscous", "expected a non-negative value", 59);
  expect_error(p + "{eps: 0}}", "platform.friction.eps", "expected a positive value, got 0", 51);
  expect_error(p + "{eps_yaw: -0.1}}", "platform.friction.eps_yaw", "expected a positive value", 55);
  expect_error(p + "{coulomb: nope}}", "platform.friction.coulomb", "nope", 55);
  // Dimensions: the body's Coulomb term is a force (the axle's is a torque), its eps a speed (the axle's a rate).
  expect_error(p + "{coulomb: Mt}}", "platform.friction.coulomb", "expected a force", 55);
  expect_error(p + "{yaw_coulomb: F}}", "platform.friction.yaw_coulomb", "expected a torque", 59);
  expect_error(p + "{eps_yaw: v0}}", "platform.friction.eps_yaw", "expected an angular rate", 55);
  expect_error(p + "{eps: Mt}}", "platform.friction.eps", "expected a speed", 51);
}
