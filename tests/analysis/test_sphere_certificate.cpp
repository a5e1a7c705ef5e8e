// omnigen check for the sphere: the Fig. 8b example of Borisov Sec. 5 against tests/data/reference/sphere_fig8b.json
// (docs/findings.md section 3, items 6-7): with the paper's own s_i = (R - h)/R the matrices do not commute and F1 is no integral;
// with s_i = 1 (the override) they are the printed I-hat and J-hat (but for the misprinted (3,3) entry of J-hat),
// equal, commute, F1 is an integral, and Eq. (5.4) has B = A, so (5.5) holds with k = 1.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <random>
#include <fstream>
#include <regex>
#include <sstream>

#include "analysis/sphere_certificate.hpp"
#include "spec/spec.hpp"
#include "support/sphere_newton_euler.hpp"
#include "support/sphere_spec_text.hpp"

using namespace omnigen;

namespace {

std::string fig8b_text() {
  std::ifstream in(std::string(OMNIGEN_SOURCE_DIR) + "/specs/sphere_fig8b.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

SphereCertificate check(const std::string& text) {
  const Spec spec = parse_spec_string(text, "sphere_fig8b.yaml");
  return make_sphere_certificate(spec, derive_sphere(spec));
}

// The wheel-rate map omega -> rates of the Newton-Euler model's no-slip condition (independent of the generator).
Eigen::MatrixXd rate_map(const ne::Vehicle& v) {
  Eigen::MatrixXd B(static_cast<Eigen::Index>(v.wheels.size()), 3);
  const std::vector<double> no_torque(v.wheels.size(), 0.0);
  for (int a = 0; a < 3; ++a) {
    const auto r = ne::solve(v, ne::V3::Unit(a), ne::V3::UnitZ(), no_torque).rate;
    for (size_t i = 0; i < r.size(); ++i) B(static_cast<Eigen::Index>(i), a) = r[i];
  }
  return B;
}

SphereCertificate check(const ne::Vehicle& v) {
  // The reader does not judge controllability (analysis/controllability.hpp does): the degenerate layout below reads.
  const Spec spec = parse_spec_string(ne::spec_text(v), "random_sphere.yaml");
  return make_sphere_certificate(spec, derive_sphere(spec));
}

// Three or more wheels on the equator with vertical roller axes: a spin about the vertical slides every roller
// along its axis, so no wheel drives it (rank B = 2). tilt turns each roller axis by that angle about the radius.
ne::Vehicle equator_vehicle(int n, double tilt) {
  ne::Vehicle v;
  v.R = 0.8;
  v.g = 9.81;
  v.m0 = 2;
  v.c0 = ne::V3(0.01, -0.02, 0.05);
  v.Ic = ne::M3::Identity() * 0.05;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * (i + 0.1 * i * i) / n;
    const ne::V3 e(std::cos(a), std::sin(a), 0);
    ne::Wheel w;
    w.h = 0.06;
    w.r = (v.R - w.h) * e;
    w.n = ne::V3::UnitZ().cross(e);
    w.alpha = std::cos(tilt) * ne::V3::UnitZ() + std::sin(tilt) * w.n;
    w.m = 0.2;
    w.J = 2e-4;
    w.Jt = 1e-4;
    v.wheels.push_back(w);
  }
  return v;
}

}  // namespace

TEST_CASE("sphere check: rolling constraints on SO(3) x T^n against the Newton-Euler model's no-slip rates") {
  // The closure is 3 + rank B and the integrable combinations are the left null vectors of B (the certificate's
  // argument); B here comes from the independent model's rates. Relations are unit vectors: k^T B = 0 to 1e-9 |B|
  // (17-digit inputs, an SVD of a matrix of condition < 1e3: rounding ~1e-13).
  std::mt19937_64 rng(5804);
  for (int n = 3; n <= 6; ++n)
    for (bool inside : {true, false}) {
      CAPTURE(n);
      CAPTURE(inside);
      const ne::Vehicle v = ne::random_vehicle(rng, n, inside);
      const SphereCertificate c = check(v);
      const Eigen::MatrixXd B = rate_map(v);
      const int rank_B = static_cast<int>(Eigen::JacobiSVD<Eigen::MatrixXd>(B).setThreshold(1e-9).rank());
      CHECK(rank_B == 3);
      CHECK(c.configuration_dim == 3 + n);
      CHECK(c.distribution.rank == 3);
      CHECK(c.closure.rank == 3 + rank_B);
      CHECK(c.integrable == n - rank_B);
      CHECK(c.nonholonomic == rank_B);
      CHECK(c.control.rank == rank_B);
      CHECK_FALSE(c.control.nearly_degenerate());
      REQUIRE(c.relations.size() == static_cast<size_t>(n - rank_B));
      for (const auto& k : c.relations) {
        const Eigen::VectorXd kv = Eigen::Map<const Eigen::VectorXd>(k.data(), n);
        CHECK(kv.norm() == doctest::Approx(1).epsilon(1e-12));
        CHECK((B.transpose() * kv).norm() <= 1e-9 * B.norm());
      }
    }
}

TEST_CASE("sphere check: a degenerate layout (spin about the vertical undriven) and one 1e-7 away from it") {
  const SphereCertificate c = check(equator_vehicle(3, 0));
  CHECK(c.control.rank == 2);
  CHECK(c.closure.rank == 5);
  CHECK(c.integrable == 1);
  CHECK(c.nonholonomic == 2);
  CHECK(sphere_certificate_text(c).find("not controllable") != std::string::npos);
  const SphereCertificate near = check(equator_vehicle(3, 1e-7));
  CHECK(near.control.rank == 3);
  CHECK(near.control.nearly_degenerate());
  CHECK(near.control.sigma_min / near.control.sigma_max < 1e-6);
  CHECK(near.closure.rank == 6);
  CHECK(near.integrable == 0);
  const std::string text = sphere_certificate_text(near);
  CHECK(text.find("every omega is reached") != std::string::npos);
  CHECK(text.find("warning: nearly degenerate") != std::string::npos);
  CHECK(sphere_certificate_json(near).find("\"controllability\": {") != std::string::npos);
}

TEST_CASE("sphere check, Fig. 8b with the paper's s_i: [I-hat, J-hat] != 0, F1 not an integral") {
  const SphereCertificate c = check(fig8b_text());
  for (double s : c.s) CHECK(s == doctest::Approx(0.5).epsilon(1e-14));
  // sphere_fig8b.json eq52_s_paper_definition
  const double Jhat[3][3] = {{0.05616, 0, 0}, {0, 0.04775, 0.007299038105676658}, {0, 0.007299038105676658, 0.037090000000000005}};
  const double Ihat[3][3] = {{0.06, 0, 0}, {0, 0.05, 0.006}, {0, 0.006, 0.04}};
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = 0; j < 3; ++j) {
      CHECK(c.Jhat[i][j] == doctest::Approx(Jhat[i][j]).epsilon(1e-12).scale(1e-3));
      CHECK(c.Ihat[i][j] == doctest::Approx(Ihat[i][j]).epsilon(1e-12).scale(1e-3));
    }
  CHECK(c.commutator[1][2] == doctest::Approx(9.030381056766585e-06).epsilon(1e-9));
  CHECK(c.commutator_rel == doctest::Approx(0.001643191889330467).epsilon(1e-9));
  CHECK_FALSE(c.commute);
  CHECK_FALSE(c.F1_integral);
  CHECK_FALSE(c.diagonal);
  CHECK(sphere_certificate_json(c).find("\"F1_integral\": false") != std::string::npos);
}

TEST_CASE("sphere check, Fig. 8b with s_i = 1: the printed matrices, I-hat = J-hat, F1 an integral, (5.5) with k = 1") {
  const std::string text = std::regex_replace(fig8b_text(), std::regex("inertia_axial: J\\}"), "inertia_axial: J, s: 1}");
  const SphereCertificate c = check(text);
  for (double s : c.s) CHECK(s == 1);
  // sphere_fig8b.json eq52_s_equal_1_as_printed (= printed_matrices_fig8b except J-hat[2][2], printed 0.041455).
  const double M[3][3] = {{0.05808, 0, 0}, {0, 0.048875, 0.00664951905283833}, {0, 0.00664951905283833, 0.038545}};
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = 0; j < 3; ++j) {
      CHECK(c.Ihat[i][j] == doctest::Approx(M[i][j]).epsilon(1e-12).scale(1e-3));
      CHECK(c.Jhat[i][j] == doctest::Approx(M[i][j]).epsilon(1e-12).scale(1e-3));
    }
  CHECK(0.041455 - c.Jhat[2][2] == doctest::Approx(0.00291).epsilon(1e-9));
  CHECK(c.commute);
  CHECK(c.F1_integral);
  REQUIRE(c.diagonal);
  CHECK(c.axes == "common eigenbasis");
  // I-hat = J-hat = K: A = sqrt(det K / det K) K^-1 and B = (K K)^(-1/2) = K^-1, so B = A and (5.5) holds with k = 1.
  for (size_t k = 0; k < 3; ++k) CHECK(c.b[k] == doctest::Approx(c.a[k]).epsilon(1e-12));
  CHECK(c.smallest_odd_k == 1);
}

TEST_CASE("sphere check with 17-digit decimals: the energy is printed at 10 digits and equals the exact one") {
  // I11 to 17 digits (a measured value) makes E's coefficients long rationals; printed numerically instead.
  std::string text = fig8b_text();
  const std::string exact_J = "I11: {value: 0.06,", measured_J = "I11: {value: 0.060000000000000031,";
  REQUIRE(text.find(exact_J) != std::string::npos);
  const SphereCertificate exact = check(text);
  text.replace(text.find(exact_J), exact_J.size(), measured_J);
  const SphereCertificate measured = check(text);
  CHECK(measured.energy_formula.find('/') == std::string::npos);  // no fractions left
  CHECK(measured.energy_formula.size() < 200);
  // Both formulas parsed back with GiNaC and compared at a few angular velocities: 10 significant digits.
  GiNaC::symtab table;
  for (const char* w : {"omega1", "omega2", "omega3"}) table[w] = GiNaC::symbol(w);
  GiNaC::parser reader(table);
  const GiNaC::ex a = reader(exact.energy_formula), b = reader(measured.energy_formula);
  for (const auto& w : std::vector<std::array<double, 3>>{{1, 0, 0}, {0.3, -1.2, 0.7}, {-2, 0.5, 1.5}}) {
    const GiNaC::exmap at = {{table["omega1"], w[0]}, {table["omega2"], w[1]}, {table["omega3"], w[2]}};
    const double ea = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(a.subs(at))).to_double();
    const double eb = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(b.subs(at))).to_double();
    CHECK(eb == doctest::Approx(ea).epsilon(1e-9));
  }
}

namespace {

// E(omega) of a printed energy formula (omega1..3 its only symbols), parsed back with GiNaC.
double printed_energy(const std::string& formula, const ne::V3& w) {
  GiNaC::symtab table;
  for (const char* s : {"omega1", "omega2", "omega3"}) table[s] = GiNaC::symbol(s);
  const GiNaC::ex e = GiNaC::parser(table)(formula);
  const GiNaC::exmap at = {{table["omega1"], w(0)}, {table["omega2"], w(1)}, {table["omega3"], w(2)}};
  return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(at))).to_double();
}

}  // namespace

TEST_CASE("sphere check of a measured layout: E is the Newton-Euler model's kinetic energy, with no function of a number") {
  // 17-digit positions and axles (the Newton-Euler model's vehicles, roller axes as vectors): E printed as a
  // quadratic form at 10 significant digits equals the independent model's kinetic energy (bodies summed) to 1e-9.
  std::mt19937_64 rng(1517);
  for (bool inside : {true, false}) {
    const ne::Vehicle v = ne::random_vehicle(rng, 4, inside);
    const SphereCertificate c = check(v);
    CAPTURE(c.energy_formula);
    CHECK(c.energy_formula.find('/') == std::string::npos);
    const std::vector<double> no_torque(v.wheels.size(), 0.0);
    for (const ne::V3& w : {ne::V3(1, 0, 0), ne::V3(0.3, -1.2, 0.7), ne::V3(-2, 0.5, 1.5)}) {
      const double T = ne::solve(v, w, ne::V3::UnitZ(), no_torque).kinetic;
      CHECK(printed_energy(c.energy_formula, w) == doctest::Approx(T).epsilon(1e-9));
    }
  }
  // Inline decimal roller angles left sin(1259977557995133/125000000000000000)-style atoms in E: none now, and E is
  // still 1/2 omega^T I-hat omega (I-hat from the kinetic matrix, E from the energy expression: two paths).
  const std::string text = R"(name: decimal_angles
surface: {sphere: {radius: 0.88813140200829666, side: outside, gravity: 9.81}}
platform: {mass: 2.1110988432127513, inertia: [[0.089154961187930301, -0.0030244863070661605, -0.00164777244285111], [-0.0030244863070661605, 0.089922001673803667, 0.0026822959481190402], [-0.00164777244285111, 0.0026822959481190402, 0.095582367896839215]], com: [0.0032381973477258325, -0.0013561768882703849, 0.012887092476192435]}
wheels:
  - {name: w0, position: [0.78367557148135125, -0.074198124283957306, 0.55946181393800065], axle: [-0.17914501684295597, 0.91088536622503313, 0.37174576330796871], roller_angle: 0.65375768405036505, radius: 0.07760680487733651, mass: 0.35428469118396044, inertia_axial: 0.0015759453941490247, inertia_diametral: 0.0003132820442846427}
  - {name: w1, position: [0.21458030801025429, 0.87882748483111206, 0.33803524602964685], axle: [-0.91437506879334518, 0.31910497225371315, -0.24917915292440154], roller_angle: -0.56983530666169824, radius: 0.07760680487733651, mass: 0.42167070169079623, inertia_axial: 0.00073501863388112688, inertia_diametral: 0.00052075551539694682}
  - {name: w2, position: [-0.56064645118460343, 0.68762582948754647, 0.38144011277571704], axle: [-0.5470864810231767, -0.70037124236632242, 0.45845011195105118], roller_angle: -0.4425610182374542, radius: 0.07760680487733651, mass: 0.30517295776175934, inertia_axial: 0.0017586683520389109, inertia_diametral: 0.00069011186607652905}
)";
  const Spec spec = parse_spec_string(text, "decimal_angles.yaml");
  const SphereCertificate c = make_sphere_certificate(spec, derive_sphere(spec));
  CAPTURE(c.energy_formula);
  CHECK(c.energy_formula.find("sin(") == std::string::npos);
  CHECK(c.energy_formula.find("cos(") == std::string::npos);
  CHECK(c.energy_formula.size() < 300);
  for (const ne::V3& w : {ne::V3(1, 0, 0), ne::V3(0.3, -1.2, 0.7), ne::V3(-2, 0.5, 1.5)}) {
    double quadratic = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) quadratic += 0.5 * w(a) * c.Ihat[static_cast<size_t>(a)][static_cast<size_t>(b)] * w(b);
    CHECK(printed_energy(c.energy_formula, w) == doctest::Approx(quadratic).epsilon(1e-9));  // 10 printed digits
  }
}
