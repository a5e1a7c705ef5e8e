// The spec error catalogue: each bad input gives an UserError naming the file, line, column, field and what was
// expected (the CLI turns it into exit status 2). Also: what a good spec parses to.
#include <doctest/doctest.h>

#include <string>

#include "analysis/controllability.hpp"
#include "spec/spec.hpp"
#include "support/symbolic.hpp"
#include "symbolic/symbols.hpp"

using namespace omnigen;

namespace {

// A valid three-wheel spec; cases below replace one line of it.
const std::string kGood =
    "name: kiwi\n"                                                                                   // 1
    "surface: plane\n"                                                                               // 2
    "parameters:\n"                                                                                  // 3
    "  r: {value: 0.05, unit: m}\n"                                                                  // 4
    "  L: 0.2\n"                                                                                     // 5
    "platform: {mass: 4, inertia: 0.1, com: [0, 0]}\n"                                               // 6
    "wheels:\n"                                                                                      // 7
    "  - {name: a, position: [L, 0], drive_angle: 90deg, radius: r, mass: 0.3, inertia_axial: 4e-4}\n"  // 8
    "  - {name: b, position: [-L/2, L*sqrt(3)/2], drive_angle: 210deg, radius: r, inertia_axial: 4e-4}\n"  // 9
    "  - {name: c, position: [-L/2, -L*sqrt(3)/2], drive_angle: 330deg, radius: r, inertia_axial: 4e-4}\n";  // 10

std::string replace_line(const std::string& text, int line, const std::string& with) {
  std::string out;
  int n = 1;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    const std::string l = text.substr(start, end - start);
    out += (n == line ? with : l) + "\n";
    ++n;
    start = end + 1;
  }
  return out;
}

struct Expected {
  int line;
  std::string field;
  std::string fragment;
};

// The two stages the programs run on a spec: read and validate (spec/), then the layout's controllability
// (analysis/controllability.hpp).
Spec read_and_check(const std::string& text, bool allow_uncontrollable = false) {
  Spec spec = parse_spec_string(text, "case.yaml");
  check_controllable(spec, allow_uncontrollable);
  return spec;
}

void expect_error(const std::string& text, const Expected& e) {
  try {
    read_and_check(text);
    FAIL("no error for a spec that should be rejected: ", e.fragment);
  } catch (const UserError& err) {
    INFO(std::string(err.what()));
    CHECK(err.pos().file == "case.yaml");
    if (e.line > 0) CHECK(err.pos().line == e.line);
    CHECK(err.field() == e.field);
    CHECK(std::string(err.what()).find(e.fragment) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("a good spec parses to exact expressions") {
  const Spec s = parse_spec_string(kGood, "good.yaml");
  CHECK(s.name == "kiwi");
  CHECK(s.wheels.size() == 3);
  CHECK(s.parameters[0].unit == "m");
  // 0.05 is kept exact (1/20), 90deg is Pi/2, so the drive direction is exactly (0, 1).
  CHECK(test::sym_equal(s.parameters[0].value, GiNaC::numeric(1, 20)));
  CHECK(test::sym_equal(s.wheels[0].drive_x, 0));
  CHECK(test::sym_equal(s.wheels[0].drive_y, 1));
  CHECK(test::sym_equal(s.wheels[1].x.value, -sym("L") / 2));
  CHECK(test::sym_equal(s.wheels[0].cos_gamma, 1));
}

TEST_CASE("contact keys: gravity, com_height and mu, with their defaults") {
  const Spec d = parse_spec_string(kGood, "good.yaml");
  CHECK(test::sym_equal(d.gravity.value, GiNaC::numeric(981, 100)));  // surface: plane means 9.81
  CHECK(!d.platform.com_height_given);
  CHECK(!d.wheels[0].mu_given);
  std::string t = replace_line(kGood, 2, "surface: {plane: {gravity: 1.62}}");
  t = replace_line(t, 6, "platform: {mass: 4, inertia: 0.1, com_height: 2*r}");
  t = replace_line(t, 8, "  - {name: a, position: [L, 0], drive_angle: 90deg, radius: r, mass: 0.3, inertia_axial: 4e-4, mu: 0.7}");
  const Spec s = parse_spec_string(t, "contact.yaml");
  CHECK(test::sym_equal(s.gravity.value, GiNaC::numeric(162, 100)));
  CHECK(s.platform.com_height_given);
  CHECK(test::sym_equal(s.platform.com_height.value, 2 * sym("r")));
  CHECK(s.wheels[0].mu_given);
  CHECK(test::sym_equal(s.wheels[0].mu.value, GiNaC::numeric(7, 10)));
  CHECK(!s.wheels[1].mu_given);
}

TEST_CASE("axle and roller-axis vectors are normalised into the angle form") {
  std::string t = replace_line(kGood, 8, "  - {name: a, position: [L, 0], axle: [-2, 0], roller_axis: [-1, 1], radius: r, inertia_axial: 4e-4}");
  const Spec s = parse_spec_string(t, "vec.yaml");
  // axle n = (-1, 0) means drive tau = n x e_z = (0, 1) (drive_angle 90deg); roller (-1, 1)/sqrt2 is gamma = 45deg.
  CHECK(test::sym_equal(s.wheels[0].drive_x, 0));
  CHECK(test::sym_equal(s.wheels[0].drive_y, 1));
  CHECK(test::sym_equal(s.wheels[0].cos_gamma, GiNaC::sqrt(GiNaC::ex(2)) / 2));
  CHECK(test::sym_equal(s.wheels[0].sin_gamma, GiNaC::sqrt(GiNaC::ex(2)) / 2));
}

TEST_CASE("spec error catalogue") {
  SUBCASE("YAML syntax error") { expect_error(replace_line(kGood, 6, "platform: {mass: 4, inertia: [0.1"), {7, "", "YAML syntax error"}); }
  SUBCASE("missing required field") {
    expect_error(replace_line(kGood, 6, "platform: {inertia: 0.1}"), {6, "platform.mass", "missing required field 'mass'"});
  }
  SUBCASE("missing wheel radius") {
    expect_error(replace_line(kGood, 9, "  - {name: b, position: [0, 1], drive_angle: 0, inertia_axial: 1}"),
                 {9, "wheels[1].radius", "missing required field 'radius'"});
  }
  SUBCASE("unknown key suggests the nearest valid one") {
    expect_error(replace_line(kGood, 6, "platform: {mass: 4, inertai: 0.1}"), {6, "platform.inertai", "did you mean 'inertia'?"});
  }
  SUBCASE("unknown top-level key") { expect_error(replace_line(kGood, 2, "surfase: plane"), {2, "surfase", "did you mean 'surface'?"}); }
  SUBCASE("wrong type: list where a number is expected") {
    expect_error(replace_line(kGood, 6, "platform: {mass: [4], inertia: 0.1}"), {6, "platform.mass", "expected a number"});
  }
  SUBCASE("wrong type: position is not a pair") {
    expect_error(replace_line(kGood, 8, "  - {name: a, position: 3, drive_angle: 0, radius: r, inertia_axial: 1}"),
                 {8, "wheels[0].position", "expected a list of two numbers"});
  }
  SUBCASE("wrong type: wheels is not a list") { expect_error(replace_line(replace_line(replace_line(replace_line(kGood, 8, ""), 9, ""), 10, ""), 7, "wheels: 3"), {7, "wheels", "expected a list of wheels"}); }
  SUBCASE("text that is not an expression") {
    expect_error(replace_line(kGood, 6, "platform: {mass: 4 kg +, inertia: 0.1}"), {6, "platform.mass", "could not parse"});
  }
  SUBCASE("undefined parameter in an expression") {
    expect_error(replace_line(kGood, 6, "platform: {mass: m0 + 1, inertia: 0.1}"), {6, "platform.mass", "undefined parameter 'm0'"});
  }
  SUBCASE("a parameter's value refers to another parameter") {
    expect_error(replace_line(kGood, 5, "  L: 4*r"), {5, "parameters.L", "undefined parameter 'r'"});
  }
  SUBCASE("duplicate parameter name") { expect_error(replace_line(kGood, 5, "  r: 0.2"), {5, "parameters.r", "duplicate"}); }
  SUBCASE("duplicate wheel name") {
    expect_error(replace_line(kGood, 9, "  - {name: a, position: [0, 1], drive_angle: 0, radius: r, inertia_axial: 1}"),
                 {9, "wheels[1].name", "duplicate wheel name 'a'"});
  }
  SUBCASE("reserved parameter name") { expect_error(replace_line(kGood, 5, "  phi: 0.2"), {5, "parameters.phi", "reserved"}); }
  SUBCASE("negative wheel mass") {
    expect_error(replace_line(kGood, 8, "  - {name: a, position: [L, 0], drive_angle: 90deg, radius: r, mass: -0.3, inertia_axial: 4e-4}"),
                 {8, "wheels[0].mass", "expected a non-negative value, got -0.3"});
  }
  SUBCASE("negative inertia") {
    expect_error(replace_line(kGood, 8, "  - {name: a, position: [L, 0], drive_angle: 90deg, radius: r, inertia_axial: -4e-4}"),
                 {8, "wheels[0].inertia_axial", "non-negative"});
  }
  SUBCASE("platform mass not positive") { expect_error(replace_line(kGood, 6, "platform: {mass: 0, inertia: 0.1}"), {6, "platform.mass", "expected a positive value, got 0"}); }
  SUBCASE("radius not positive (through a parameter)") { expect_error(replace_line(kGood, 4, "  r: -0.05"), {8, "wheels[0].radius", "expected a positive value"}); }
  SUBCASE("zero-length axle") {
    expect_error(replace_line(kGood, 8, "  - {name: a, position: [L, 0], axle: [0, 0], radius: r, inertia_axial: 4e-4}"),
                 {8, "wheels[0].axle", "non-zero vector"});
  }
  SUBCASE("zero-length roller axis") {
    expect_error(replace_line(kGood, 8, "  - {name: a, position: [L, 0], drive_angle: 0, roller_axis: [0, 0], radius: r, inertia_axial: 4e-4}"),
                 {8, "wheels[0].roller_axis", "non-zero vector"});
  }
  SUBCASE("roller angle of 90deg") {
    expect_error(replace_line(kGood, 8, "  - {name: a, position: [L, 0], drive_angle: 90deg, roller_angle: 90deg, radius: r, inertia_axial: 4e-4}"),
                 {8, "wheels[0].roller_angle", "cos gamma = 0"});
  }
  SUBCASE("roller angle of -90deg") {
    expect_error(replace_line(kGood, 8, "  - {name: a, position: [L, 0], drive_angle: 90deg, roller_angle: -pi/2, radius: r, inertia_axial: 4e-4}"),
                 {8, "wheels[0].roller_angle", "cannot drive"});
  }
  SUBCASE("fewer than 3 wheels") { expect_error(replace_line(kGood, 10, ""), {8, "wheels", "at least 3 wheels"}); }
  SUBCASE("all rollers parallel: not controllable") {
    const std::string t = replace_line(replace_line(replace_line(kGood, 8,
        "  - {name: a, position: [L, 0], drive_angle: 0, radius: r, inertia_axial: 4e-4}"), 9,
        "  - {name: b, position: [0, L], drive_angle: 0, radius: r, inertia_axial: 4e-4}"), 10,
        "  - {name: c, position: [0, -L], drive_angle: 0, radius: r, inertia_axial: 4e-4}");
    expect_error(t, {8, "wheels", "all roller axes are parallel"});
    // With the flag it is a warning, and the spec parses.
    const Spec s = read_and_check(t, true);
    REQUIRE(s.warnings.size() == 1);
    CHECK(s.warnings[0].find("rank 2") != std::string::npos);
    // The reader alone does not judge the layout: it is valid input.
    CHECK(parse_spec_string(t, "case.yaml").warnings.empty());
  }
  SUBCASE("two wheels acting as one") {
    // a and b on one line along their common roller axis: equal columns of G; with c the rank is still < 3
    // when c also lies on that line.
    const std::string t = replace_line(replace_line(replace_line(kGood, 8,
        "  - {name: a, position: [L, 0], drive_angle: 0, radius: r, inertia_axial: 4e-4}"), 9,
        "  - {name: b, position: [-L, 0], drive_angle: 0, radius: r, inertia_axial: 4e-4}"), 10,
        "  - {name: c, position: [0, 0], drive_angle: 90deg, radius: r, inertia_axial: 4e-4}");
    expect_error(t, {8, "wheels", "wheels a and b act as one"});
  }
  // Contact keys (docs/contact.md): gravity on the plane, the platform's CoM height, a wheel's mu.
  SUBCASE("plane gravity not positive") {
    expect_error(replace_line(kGood, 2, "surface: {plane: {gravity: -9.81}}"), {2, "surface.plane.gravity", "expected a positive value"});
  }
  SUBCASE("plane gravity not a number") {
    expect_error(replace_line(kGood, 2, "surface: {plane: {gravity: [9.81]}}"), {2, "surface.plane.gravity", "expected a number"});
  }
  SUBCASE("unknown key under surface.plane") {
    expect_error(replace_line(kGood, 2, "surface: {plane: {gravitiy: 9.81}}"), {2, "surface.plane.gravitiy", "did you mean 'gravity'?"});
  }
  SUBCASE("surface.plane is not a mapping") {
    expect_error(replace_line(kGood, 2, "surface: {plane: 9.81}"), {2, "surface.plane", "expected a mapping with key gravity"});
  }
  SUBCASE("unknown key beside plane") {
    expect_error(replace_line(kGood, 2, "surface: {plane: {gravity: 9.81}, tilt: 3}"), {2, "surface.tilt", "unknown key 'tilt'"});
  }
  SUBCASE("negative com_height") {
    expect_error(replace_line(kGood, 6, "platform: {mass: 4, inertia: 0.1, com_height: -r}"), {6, "platform.com_height", "expected a non-negative value"});
  }
  SUBCASE("com_height of an undefined parameter") {
    expect_error(replace_line(kGood, 6, "platform: {mass: 4, inertia: 0.1, com_height: hc}"), {6, "platform.com_height", "undefined parameter 'hc'"});
  }
  SUBCASE("wheel centres on one line (controllable, but cannot stand): an error where contact is asked for") {
    const std::string line = replace_line(replace_line(replace_line(kGood, 8,
        "  - {name: a, position: [L, 0], drive_angle: 0, radius: r, inertia_axial: 4e-4}"), 9,
        "  - {name: b, position: [0, 0], drive_angle: 90deg, radius: r, inertia_axial: 4e-4}"), 10,
        "  - {name: c, position: [-L, 0], drive_angle: 90deg, roller_angle: 45deg, radius: r, inertia_axial: 4e-4}");
    // Without a CoM height or a friction coefficient the layout derives (its normal loads are not asked for).
    CHECK_NOTHROW(parse_spec_string(line, "case.yaml"));
    const std::string t = replace_line(line, 6, "platform: {mass: 4, inertia: 0.1, com: [0, 0], com_height: 0.05}");
    expect_error(t, {8, "wheels", "lie on one line"});
    // Not standing and not controllable: the reader's error comes first (the layout is judged after reading).
    const std::string both = replace_line(replace_line(replace_line(t, 8,
        "  - {name: a, position: [L, 0], drive_angle: 0, radius: r, inertia_axial: 4e-4}"), 9,
        "  - {name: b, position: [0, 0], drive_angle: 0, radius: r, inertia_axial: 4e-4}"), 10,
        "  - {name: c, position: [-L, 0], drive_angle: 0, radius: r, inertia_axial: 4e-4}");
    expect_error(both, {8, "wheels", "lie on one line"});
    Spec no_contact = parse_spec_string(replace_line(both, 6, "platform: {mass: 4, inertia: 0.1, com: [0, 0]}"), "case.yaml");
    CHECK_THROWS_WITH_AS(check_controllable(no_contact, false), doctest::Contains("not controllable"), UserError);
  }
  SUBCASE("mu not positive") {
    expect_error(replace_line(kGood, 8, "  - {name: a, position: [L, 0], drive_angle: 90deg, radius: r, inertia_axial: 4e-4, mu: 0}"),
                 {8, "wheels[0].mu", "expected a positive value, got 0"});
  }
  SUBCASE("mu misspelt") {
    expect_error(replace_line(kGood, 8, "  - {name: a, position: [L, 0], drive_angle: 90deg, radius: r, inertia_axial: 4e-4, muu: 0.5}"),
                 {8, "wheels[0].muu", "did you mean 'mu'?"});
  }
  // The sphere's own validation cases are in test_sphere_spec.cpp.
  SUBCASE("sphere without radius and side") { expect_error(replace_line(kGood, 2, "surface: sphere"), {2, "surface", "needs its radius and side"}); }
  SUBCASE("unknown surface") { expect_error(replace_line(kGood, 2, "surface: ice"), {2, "surface", "expected 'plane'"}); }
  SUBCASE("name is not an identifier") { expect_error(replace_line(kGood, 1, "name: my robot"), {1, "name", "expected an identifier"}); }
}

TEST_CASE("a missing file is reported") {
  CHECK_THROWS_AS(parse_spec_file("/nonexistent/spec.yaml"), UserError);
}
