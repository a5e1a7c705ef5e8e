// omnigen check at the scale of measured layouts: the numeric formulas (doubles, closed-form bracket coefficients)
// against the exact path (derive_chaplygin with GiNaC, evaluated afterwards) on random layouts with small exact
// numbers, and the rank rule on exactly degenerate layouts written with 17-digit decimals and perturbed by 1e-7.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "analysis/certificate.hpp"
#include "formalism/chaplygin.hpp"
#include "spec/spec.hpp"
#include "symbolic/symbols.hpp"

using namespace omnigen;

namespace {

std::string decimal(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

struct Wheel {
  std::string x, y, drive, roller;
};

std::string layout(const std::string& name, const std::vector<Wheel>& wheels) {
  std::string s = "name: " + name + "\nplatform: {mass: 4.1, inertia: 0.12, com: [0.01, -0.02]}\nwheels:\n";
  for (size_t i = 0; i < wheels.size(); ++i)
    s += "  - {name: w" + std::to_string(i) + ", position: [" + wheels[i].x + ", " + wheels[i].y + "], drive_angle: " + wheels[i].drive +
         ", roller_angle: " + wheels[i].roller + ", radius: 0.05, mass: 0.3, inertia_axial: 4e-4, inertia_diametral: 2e-4}\n";
  return s;
}

// Rational-friendly: positions to two decimals, drive angles multiples of 30deg, roller angles 0 or +-45deg
// (their cosines are exact), so that the exact path finishes in a fraction of a second.
std::string friendly_layout(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pos(-25, 25), drive(0, 11), roller(-1, 1);
  std::vector<Wheel> w;
  for (int i = 0; i < n; ++i)
    w.push_back({decimal(pos(rng) / 100.0), decimal(pos(rng) / 100.0), std::to_string(30 * drive(rng)) + "deg",
                 std::to_string(45 * roller(rng)) + "deg"});
  return layout("friendly" + std::to_string(seed), w);
}

double coefficient(const GiNaC::ex& e, const GiNaC::ex& s, const GiNaC::exmap& values) {
  return evaluate(GiNaC::expand(e).coeff(s, 1), values);
}

// The rank rule of numeric_rank.hpp and the warning, for a layout made degenerate and then perturbed.
void check_degenerate_then_perturbed(const std::string& exact, const std::string& perturbed) {
  const Spec s0 = parse_spec_string(exact, "degenerate.yaml");
  const Certificate c0 = make_certificate(s0, derive_plane(s0), {});
  CHECK(c0.control.rank_G == 2);
  CHECK_FALSE(c0.controllable);
  // The third singular value is rounding of the 17-digit decimals: far below the 1e-9 rank threshold.
  CHECK(c0.control.G.sigma_next < 1e-12 * c0.control.G.sigma_max);
  CHECK(certificate_text(c0).find("NOT controllable") != std::string::npos);

  const Spec s1 = parse_spec_string(perturbed, "perturbed.yaml");
  const Certificate c1 = make_certificate(s1, derive_plane(s1), {});
  CHECK(c1.control.rank_G == 3);
  CHECK(c1.controllable);
  const double ratio = c1.control.G.sigma_min / c1.control.G.sigma_max;
  CHECK(ratio > 1e-9);  // counted,
  CHECK(ratio < 1e-6);  // but nearly degenerate
  REQUIRE(c1.warnings.size() >= 1);
  CHECK(c1.warnings[0].find("nearly degenerate") != std::string::npos);
  CHECK(c1.warnings[0].find("sigma_min = ") != std::string::npos);
  CHECK((c1.warnings[0].find("translation along") != std::string::npos || c1.warnings[0].find("rotation about") != std::string::npos));
  const std::string json = certificate_json(c1);
  CHECK(json.find("\"sigma_min\": ") != std::string::npos);
  CHECK(json.find("\"gap\": ") != std::string::npos);
  CHECK(json.find("nearly degenerate") != std::string::npos);
  // The weakest motion is the one the wheels barely turn: |B z| / |z| small against a generic motion.
  Eigen::MatrixXd G(3, c1.wheels);
  const GiNaC::exmap values = s1.parameter_values();
  const PlaneEquations eq = derive_plane(s1);
  for (int i = 0; i < c1.wheels; ++i) {
    const auto& w = eq.vehicle.wheels[static_cast<size_t>(i)];
    const double x = evaluate(w.x, values), y = evaluate(w.y, values), ax = evaluate(w.roller_x, values), ay = evaluate(w.roller_y, values);
    G.col(i) << ax, ay, x * ay - y * ax;
  }
  const Eigen::VectorXd z = c1.control.G.weakest;
  CHECK((G.transpose() * z).norm() < 1e-5 * G.norm() * z.norm());
}

}  // namespace

TEST_CASE("numeric formulas equal the exact path on random rational-friendly layouts, n = 3..6") {
  int compared = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const int n = 3 + static_cast<int>(seed % 4);
    const Spec spec = parse_spec_string(friendly_layout(n, seed), "friendly.yaml");
    const PlaneEquations eq = derive_plane(spec);
    const Certificate num = make_certificate(spec, eq, {}, FormulaMode::numeric);
    const Certificate exact = make_certificate(spec, eq, {}, FormulaMode::symbolic);
    CAPTURE(seed);
    CHECK(num.formulas == "numeric");
    CHECK(exact.formulas == "symbolic");
    CHECK(num.constraint_rank == exact.constraint_rank);
    CHECK(num.closure_rank == exact.closure_rank);
    CHECK(num.controllable == exact.controllable);
    CHECK(num.control_fields_rank == exact.control_fields_rank);
    CHECK(num.independent == exact.independent);
    CHECK(num.integrable.size() == exact.integrable.size());
    CHECK(num.nonholonomic.size() == exact.nonholonomic.size());
    CHECK(num.constraint_rows.size() == exact.constraint_rows.size());
    if (!num.controllable) continue;
    CHECK(num.brackets.size() == exact.brackets.size());
    // The exact maps, evaluated: phi = P_2 . q, dependent angles W_i . q, brackets at a heading.
    const ChaplyginEquations ch = derive_chaplygin(spec, eq, num.independent);
    const GiNaC::exmap values = spec.parameter_values();
    for (size_t j = 0; j < 3; ++j) CHECK(num.detail.P(2, static_cast<Eigen::Index>(j)) == doctest::Approx(coefficient(ch.integrable[0].second, ch.q[j], values)).epsilon(1e-12));
    size_t rel = 1;
    for (size_t i = 0; i < eq.vehicle.wheels.size(); ++i) {
      if (std::find(ch.independent.begin(), ch.independent.end(), i) != ch.independent.end()) continue;
      for (size_t j = 0; j < 3; ++j)
        CHECK(num.detail.W(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) ==
              doctest::Approx(coefficient(ch.integrable[rel].second, ch.q[j], values)).scale(1).epsilon(1e-12));
      ++rel;
    }
    GiNaC::exmap at = values;
    const double phi = 0.37;
    at[sym("phi")] = phi;
    size_t k = 0;
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = i + 1; j < 3; ++j, ++k) {
        const auto& b = num.detail.bracket_coefficients[k];
        CHECK(b[0] * std::cos(phi) + b[1] * std::sin(phi) == doctest::Approx(evaluate(ch.alpha(i, j), at)).scale(1e-3).epsilon(1e-12));
        CHECK(b[2] * std::cos(phi) + b[3] * std::sin(phi) == doctest::Approx(evaluate(ch.beta(i, j), at)).scale(1e-3).epsilon(1e-12));
      }
    ++compared;
  }
  CHECK(compared >= 8);  // most random layouts are controllable; the comparison must not be vacuous
}

TEST_CASE("automatic formula mode: symbolic for the bundled specs, numeric for measured decimals") {
  const Spec z = parse_spec_file(OMNIGEN_SOURCE_DIR "/specs/zeidis2019.yaml");
  CHECK(make_certificate(z, derive_plane(z), {}).formulas == "symbolic");
  std::vector<Wheel> w;
  for (int i = 0; i < 5; ++i) {
    const double a = 2 * M_PI * i / 5 + 0.1 * i;
    w.push_back({decimal(0.2 * std::cos(a)), decimal(0.2 * std::sin(a)), decimal(a + M_PI / 2), decimal(0.1 * i - 0.2)});
  }
  const Spec d = parse_spec_string(layout("decimals", w), "decimals.yaml");
  const Certificate c = make_certificate(d, derive_plane(d), {});
  CHECK(c.formulas == "numeric");
  CHECK(c.closure_rank == 5);
  CHECK(c.closure_headings >= 2);
  CHECK(c.integrable.size() == 3);
  CHECK(c.brackets.size() == 6);
  CHECK(c.warnings.empty());
  CHECK(certificate_text(c).find("formulas: numeric") != std::string::npos);
}

TEST_CASE("parallel rollers written with 17-digit decimals are degenerate; perturbed by 1e-7, nearly degenerate") {
  // Roller axis direction = drive angle + roller angle: the same theta = atan(1/2) for every wheel.
  const double theta = std::atan(0.5);
  const double drive[] = {theta - 0.6, theta + 0.5 + M_PI, theta - 0.2 + M_PI / 2};
  const double pos[][2] = {{0.25, 0.05}, {-0.12, 0.21}, {-0.1, -0.23}};
  auto make = [&](double eps) {
    std::vector<Wheel> w;
    for (int i = 0; i < 3; ++i)
      w.push_back({decimal(pos[i][0]), decimal(pos[i][1]), decimal(drive[i]), decimal(theta - drive[i] + (i == 2 ? eps : 0) + (i == 1 ? M_PI : 0))});
    return layout("parallel", w);
  };
  check_degenerate_then_perturbed(make(0), make(1e-7));
}

TEST_CASE("three collinear omniwheels with parallel axles (17-digit decimals) are degenerate; perturbed by 1e-7, nearly degenerate") {
  const double theta = 0.7853981633974483 * 0.9;  // the line of the centres
  const double t[] = {-0.21851998340770557, 0.06641528105854927, 0.27};
  auto make = [&](double eps) {
    std::vector<Wheel> w;
    for (int i = 0; i < 3; ++i)
      w.push_back({decimal(t[i] * std::cos(theta)), decimal(t[i] * std::sin(theta)), decimal(theta + M_PI / 2 + (i == 0 ? eps : 0)), "0"});
    return layout("collinear", w);
  };
  check_degenerate_then_perturbed(make(0), make(1e-7));
}
