// Units, angles and layouts as a user writes them from a measurement sheet: parameter units convert to SI
// exactly (checked against the units' definitions worked out here), unknown units and units of the wrong
// dimension are errors naming file:line:column, a bare angle beyond one turn warns, two wheels at one place are
// an error, and an uncontrollable layout says in words which body motion the wheels cannot drive.
#include <doctest/doctest.h>

#include <string>

#include "analysis/controllability.hpp"
#include "omnigen/units.hpp"
#include "spec/spec.hpp"
#include "symbolic/symbols.hpp"

using namespace omnigen;

namespace {

// A three-wheel spec with the parameter lines, the platform line and the wheel lines given.
std::string spec(const std::string& params, const std::string& platform = "platform: {mass: m0, inertia: 0.1}",
                 const std::string& a = "  - {name: a, position: [L, 0], drive_angle: 90deg, radius: r, inertia_axial: 4e-4}",
                 const std::string& b = "  - {name: b, position: [-L/2, L*sqrt(3)/2], drive_angle: 210deg, radius: r, inertia_axial: 4e-4}",
                 const std::string& c = "  - {name: c, position: [-L/2, -L*sqrt(3)/2], drive_angle: 330deg, radius: r, inertia_axial: 4e-4}") {
  return "name: units\n"                 // 1
         "parameters:\n"                 // 2
         "  L: 0.2\n"                    // 3
         "  m0: {value: 4, unit: kg}\n"  // 4
         + params + "\n"                 // 5
         + platform + "\n"               // 6
         "wheels:\n"                     // 7
         + a + "\n" + b + "\n" + c + "\n";  // 8, 9, 10
}

const Parameter& param(const Spec& s, const std::string& name) {
  for (const auto& p : s.parameters)
    if (p.name == name) return p;
  FAIL("no parameter ", name);
  return s.parameters.front();
}

bool equal(const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).normal().is_zero(); }

// The spec read, then its layout judged (analysis/controllability.hpp), as the programs do.
std::string error_of(const std::string& text) {
  try {
    Spec spec = parse_spec_string(text, "case.yaml");
    check_controllable(spec, false);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("units: the table's factors and dimensions follow the SI definitions") {
  using namespace units;
  auto factor = [](const char* u) { return parse(u)->factor(); };
  CHECK(factor("mm") == doctest::Approx(1e-3).epsilon(1e-15));
  CHECK(factor("g cm^2") == doctest::Approx(1e-3 * 1e-4).epsilon(1e-15));  // g = 1e-3 kg, cm^2 = 1e-4 m^2
  CHECK(factor("mN m") == doctest::Approx(1e-3).epsilon(1e-15));
  CHECK(factor("ns") == doctest::Approx(1e-9).epsilon(1e-15));
  CHECK(factor("deg/s") == doctest::Approx(M_PI / 180).epsilon(1e-15));
  CHECK(factor("rpm") == doctest::Approx(2 * M_PI / 60).epsilon(1e-15));
  CHECK(parse("kg m^2")->dim == dims::inertia);
  CHECK(parse("g cm^2")->dim == dims::inertia);
  CHECK(parse("Nm")->dim == parse("N m")->dim);
  CHECK(parse("N m s")->dim == dims::viscous);
  CHECK(parse("m/s^2")->dim == dims::acceleration);
  CHECK(parse("Ohm")->dim == dims::resistance);
  // N m/A and V s/rad are one motor constant in SI (rad dimensionless), but not equal with rad counted.
  CHECK(parse("N m/A")->dim.same_si(parse("V s/rad")->dim));
  CHECK(parse("N m/A")->dim != parse("V s/rad")->dim);
  CHECK(parse("V s/rad")->dim.same_si(dims::motor_constant));
  CHECK(si_name(dims::motor_constant) == "kg m^2 s^-2 A^-1");
  std::string why;
  CHECK_FALSE(parse("gm cm^2", &why));
  CHECK(why.find("'gm'") != std::string::npos);
  CHECK_FALSE(parse("m^5"));
  CHECK_FALSE(parse("furlong"));
  CHECK_FALSE(parse(""));
  CHECK_FALSE(parse("/s"));
}

TEST_CASE("units: spec parameters convert to SI exactly, and the parameter keeps what was written") {
  const Spec s = parse_spec_string(spec("  r: {value: 47.5, unit: mm}\n  J: {value: 12, unit: g cm^2}\n"
                                        "  beta: {value: 45, unit: deg}\n  w: {value: 60, unit: rpm}"),
                                   "case.yaml");
  CHECK(equal(param(s, "r").value, GiNaC::numeric(475, 10000)));  // 47.5 mm = 0.0475 m
  CHECK(param(s, "r").unit == "m");
  CHECK(param(s, "r").given == "47.5 mm");
  CHECK(equal(param(s, "J").value, GiNaC::numeric(12, 10000000)));  // 12 g cm^2 = 12e-7 kg m^2
  CHECK(param(s, "J").unit == "kg m^2");
  CHECK(equal(param(s, "beta").value, GiNaC::Pi / 4));
  CHECK(equal(param(s, "w").value, 2 * GiNaC::Pi));  // 60 rev/min = 2 pi rad/s
  // Already SI: kept as written, nothing converted.
  CHECK(param(s, "m0").unit == "kg");
  CHECK(param(s, "m0").given.empty());
  // The wheel radius field now holds 0.0475 m.
  CHECK(equal(s.wheels[0].radius.value.subs(s.parameter_values()), GiNaC::numeric(475, 10000)));
}

TEST_CASE("units: an unknown unit, and a parameter of the wrong dimension used as a field, are errors") {
  std::string e = error_of(spec("  r: {value: 0.05, unit: gm cm^2}"));
  CHECK(e.find("case.yaml:5:") == 0);
  CHECK(e.find("'parameters.r.unit'") != std::string::npos);
  CHECK(e.find("unknown unit 'gm cm^2'") != std::string::npos);
  // A mass given in mm.
  e = error_of(spec("  r: 0.05\n  mp: {value: 4, unit: mm}", "platform: {mass: mp, inertia: 0.1}"));
  CHECK(e.find("case.yaml:7:") == 0);
  CHECK(e.find("'platform.mass'") != std::string::npos);
  CHECK(e.find("parameter 'mp' is a length (unit 'mm'), expected a mass (kg)") != std::string::npos);
  // A wheel radius in kg.
  e = error_of(spec("  r: {value: 0.05, unit: kg}"));
  CHECK(e.find("case.yaml:8:") == 0);
  CHECK(e.find("expected a length (m)") != std::string::npos);
  // Inside an expression parameters are SI and not checked (documented).
  CHECK(error_of(spec("  r: 0.05\n  mp: {value: 4, unit: mm}", "platform: {mass: 1000*mp, inertia: 0.1}")).empty());
  // V s/rad is a motor constant like N m/A.
  const std::string motor = "  - {name: a, position: [L, 0], drive_angle: 90deg, radius: r, inertia_axial: 4e-4, "
                            "actuator: {type: current, torque_constant: k}}";
  CHECK(error_of(spec("  r: 0.05\n  k: {value: 0.5, unit: V s/rad}", "platform: {mass: m0, inertia: 0.1}", motor)).empty());
  CHECK(error_of(spec("  r: 0.05\n  k: {value: 0.5, unit: N m/A}", "platform: {mass: m0, inertia: 0.1}", motor)).empty());
  CHECK(error_of(spec("  r: 0.05\n  k: {value: 0.5, unit: N m}", "platform: {mass: m0, inertia: 0.1}", motor))
            .find("expected a motor constant") != std::string::npos);
}

TEST_CASE("units: a bare angle is radians, and one beyond a turn warns with did-you-mean") {
  const Spec s = parse_spec_string(
      spec("  r: 0.05", "platform: {mass: m0, inertia: 0.1}",
           "  - {name: a, position: [L, 0], drive_angle: 90, radius: r, inertia_axial: 4e-4}"),
      "case.yaml");
  REQUIRE(s.warnings.size() == 1);
  CHECK(s.warnings[0].find("case.yaml:8:") == 0);
  CHECK(s.warnings[0].find("wheels[0].drive_angle") != std::string::npos);
  CHECK(s.warnings[0].find("did you mean 90deg?") != std::string::npos);
  CHECK(equal(GiNaC::cos(GiNaC::ex(90)) - s.wheels[0].drive_x, 0));  // it is still 90 rad, as written
  // Within one turn, or in degrees: no warning.
  CHECK(parse_spec_string(spec("  r: 0.05"), "case.yaml").warnings.empty());
  CHECK(parse_spec_string(spec("  r: 0.05", "platform: {mass: m0, inertia: 0.1}",
                               "  - {name: a, position: [L, 0], drive_angle: 1.5707963267948966, radius: r, inertia_axial: 4e-4}"),
                          "case.yaml").warnings.empty());
}

TEST_CASE("layouts: two wheels at one position are an error at the second") {
  const std::string e = error_of(spec("  r: 0.05", "platform: {mass: m0, inertia: 0.1}",
                                      "  - {name: a, position: [L, 0], drive_angle: 90deg, radius: r, inertia_axial: 4e-4}",
                                      "  - {name: b, position: [0.2, 0.0], drive_angle: 0deg, radius: r, inertia_axial: 4e-4}"));
  CHECK(e.find("case.yaml:9:") == 0);
  CHECK(e.find("'wheels[1].position'") != std::string::npos);
  CHECK(e.find("wheel 'b' is at the same position as wheel 'a' (line 8)") != std::string::npos);
}

TEST_CASE("layouts: an uncontrollable layout names the body motion the wheels cannot drive") {
  // Omniwheels all driving along body x at y = 0, L, -L: every column of G is (1, 0, -y_i), so G^T z = 0 only for
  // z = (0, 1, 0): no wheel can push sideways.
  std::string e = error_of(spec("  r: 0.05", "platform: {mass: m0, inertia: 0.1}",
                                "  - {name: a, position: [L, 0], drive_angle: 0, radius: r, inertia_axial: 4e-4}",
                                "  - {name: b, position: [0, L], drive_angle: 0, radius: r, inertia_axial: 4e-4}",
                                "  - {name: c, position: [0, -L], drive_angle: 0, radius: r, inertia_axial: 4e-4}"));
  CHECK(e.find("the wheels cannot drive sideways translation along body y") != std::string::npos);
  // a and b on the x axis driving along x, c at O driving along y: columns (1, 0, 0), (1, 0, 0), (0, 1, 0);
  // G^T z = 0 for z = (0, 0, 1): the vehicle cannot yaw.
  e = error_of(spec("  r: 0.05", "platform: {mass: m0, inertia: 0.1}",
                    "  - {name: a, position: [L, 0], drive_angle: 0, radius: r, inertia_axial: 4e-4}",
                    "  - {name: b, position: [-L, 0], drive_angle: 0, radius: r, inertia_axial: 4e-4}",
                    "  - {name: c, position: [0, 0], drive_angle: 90deg, radius: r, inertia_axial: 4e-4}"));
  CHECK(e.find("the wheels cannot drive yaw in place (rotation about O)") != std::string::npos);
  // Rollers at y = 0.1 driving along x, c at (0, 0.1) along y: columns (1, 0, -0.1), (1, 0, -0.1), (0, 1, 0);
  // z = (0.1, 0, 1)/|.|: O moves with omega (p_y, -p_x) for a rotation about p, so p = (0, 0.1), the point
  // where c sits on the line of a and b.
  e = error_of(spec("  r: 0.05", "platform: {mass: m0, inertia: 0.1}",
                    "  - {name: a, position: [L, 0.1], drive_angle: 0, radius: r, inertia_axial: 4e-4}",
                    "  - {name: b, position: [-L, 0.1], drive_angle: 0, radius: r, inertia_axial: 4e-4}",
                    "  - {name: c, position: [0, 0.1], drive_angle: 90deg, radius: r, inertia_axial: 4e-4}"));
  CHECK(e.find("rotation about the body point (0, 0.1)") != std::string::npos);
}
