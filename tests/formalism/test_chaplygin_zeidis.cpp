// Chaplygin's equations and the pseudo-inverse model of zeidis2019 against Zeidis & Zimmermann (2019),
// symbolically, with the misprints of docs/findings.md section 2 corrected:
//   exact model: integrals (16), bracket coefficients (20) with the prefactor R^2/(2 sqrt2 (rho+l)), T* (61),
//   P_s (62), Q (63), the equations (64) and their solution (65)-(66), and (67);
//   pseudo-inverse model: (36)/(46)/(58), (48), bracket coefficients (50) with beta_14, beta_23 = R^2/(4 sqrt2 (rho+l)),
//   Lagrange II (41)-(43), with nonholonomic terms (53)-(57).
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "formalism/chaplygin.hpp"
#include "spec/spec.hpp"
#include "support/symbolic.hpp"
#include "symbolic/symbols.hpp"

using namespace omnigen;
using GiNaC::ex;
using GiNaC::matrix;
using omnigen::test::sym_equal;

namespace {

struct Zeidis {
  Spec spec = parse_spec_file(OMNIGEN_SOURCE_DIR "/specs/zeidis2019.yaml");
  PlaneEquations eq = derive_plane(spec);
  ex R = sym("R"), rho = sym("rho"), l = sym("l"), J1 = sym("J1"), psi = sym("phi");
  ex ms = sym("m0") + 4 * sym("m1");
  ex JC = sym("J0") + 4 * (sym("J2") + sym("m1") * (rho * rho + l * l));
  ex A = ms * R * R / 8 + JC * R * R / (16 * pow(rho + l, 2)) + J1;  // Eq. (39)
  ex B = JC * R * R / (16 * pow(rho + l, 2));
  ex C = ms * R * R / 8 - JC * R * R / (16 * pow(rho + l, 2));
  ex tau(int i) const { return eq.vehicle.wheels[static_cast<size_t>(i)].torque; }
  ex rate(int i) const { return eq.vehicle.wheels[static_cast<size_t>(i)].rate; }
  ex angle(int i) const { return eq.vehicle.wheels[static_cast<size_t>(i)].angle; }
};

// True if the claimed accelerations satisfy M* qdd + P_s = Q (checking a solution is far cheaper than a symbolic
// inverse of the 4x4 mass matrix, and equivalent since M* is invertible).
bool solves(const ChaplyginEquations& ch, const std::vector<ex>& qdd) {
  for (size_t s = 0; s < ch.qdot.size(); ++s) {
    ex r = ch.extra[s] - ch.forces[s];
    for (size_t k = 0; k < ch.qdot.size(); ++k) r += ch.Mstar(static_cast<unsigned>(s), static_cast<unsigned>(k)) * qdd[k];
    if (!sym_equal(r, 0)) return false;
  }
  return true;
}

// The spec with every number evaluated to a float at the parameter values: a numeric layout, so the symbolic
// linear algebra of a general layout (trigonometric functions of ten free parameters) stays small.
Spec numeric_spec(Spec s) {
  const GiNaC::exmap at = s.parameter_values();
  auto f = [&](GiNaC::ex& e) { e = GiNaC::evalf(e.subs(at)); };
  f(s.platform.mass.value), f(s.platform.inertia.value), f(s.platform.com_x.value), f(s.platform.com_y.value);
  for (auto& w : s.wheels) {
    f(w.x.value), f(w.y.value), f(w.drive_x), f(w.drive_y), f(w.roller_x), f(w.roller_y), f(w.cos_gamma), f(w.sin_gamma);
    f(w.radius.value), f(w.mass.value), f(w.inertia_axial.value), f(w.inertia_diametral.value);
  }
  return s;
}

}  // namespace

TEST_CASE("Chaplygin, zeidis2019, independent fl, fr, rl: Zeidis Eq. (16), (20), (61)-(67)") {
  const Zeidis z;
  const ChaplyginEquations ch = derive_chaplygin(z.spec, z.eq, {"fl", "fr", "rl"});
  const ex R = z.R, rl = z.rho + z.l, psi = z.psi;
  // (16): psi = R/(2(rho+l)) (phi2 - phi3) + C1, phi4 = phi1 + phi2 - phi3 + C2.
  REQUIRE(ch.integrable.size() == 2);
  CHECK(sym_equal(ch.integrable[0].second, R / (2 * rl) * (z.angle(1) - z.angle(2))));
  CHECK(sym_equal(ch.integrable[1].first, z.angle(3)));
  CHECK(sym_equal(ch.integrable[1].second, z.angle(0) + z.angle(1) - z.angle(2)));
  // (18): a_i, b_i.
  const ex s2 = GiNaC::sqrt(ex(2));
  CHECK(sym_equal(ch.a[0], R / s2 * (cos(psi) + sin(psi)) / s2));  // cos(psi - pi/4)
  CHECK(sym_equal(ch.a[1], R / 2 * cos(psi)));
  CHECK(sym_equal(ch.a[2], -R / 2 * sin(psi)));
  CHECK(sym_equal(ch.b[1], R / 2 * sin(psi)));
  CHECK(sym_equal(ch.b[2], R / 2 * cos(psi)));
  // (20), corrected prefactor k = R^2 / (2 sqrt2 (rho + l)) (docs/findings.md section 2).
  const ex k = R * R / (2 * s2 * rl);
  auto same = [&](const ex& a, const ex& b) { return sym_equal(GiNaC::expand(a), GiNaC::expand(GiNaC::expand(b).subs(GiNaC::lst{}, GiNaC::lst{}))); };
  const ex sm = (sin(psi) - cos(psi)) / s2, sp = (sin(psi) + cos(psi)) / s2;  // sin(psi -+ pi/4)
  CHECK(same(ch.alpha(0, 1), -k * sm));
  CHECK(same(ch.alpha(0, 2), k * sm));
  CHECK(same(ch.alpha(1, 2), k * sp));
  CHECK(same(ch.beta(0, 1), k * sp));
  CHECK(same(ch.beta(0, 2), -k * sp));
  CHECK(same(ch.beta(1, 2), k * sm));
  // The printed prefactor R^2/(2 sqrt2) is wrong: the comparison must fail with it.
  CHECK_FALSE(same(ch.alpha(0, 1), -R * R / (2 * s2) * sm));
  // (61) via (64)'s coefficients, (62), (63).
  const ex AC = z.A + z.C, AB = z.A + z.B, A2BC = z.A + 2 * z.B - z.C;
  const matrix M64{{2 * AC, AC, -AC}, {AC, 2 * AB, -A2BC}, {-AC, -A2BC, 2 * AB}};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) CHECK(sym_equal(ch.Mstar(i, j), M64(i, j)));
  const ex BC = z.B + z.C, d1 = z.rate(0), d2 = z.rate(1), d3 = z.rate(2);
  CHECK(sym_equal(ch.extra[0], -R * BC / rl * (d2 + d3) * (d2 - d3)));
  CHECK(sym_equal(ch.extra[1], R * BC / rl * (d1 - d3) * (d2 - d3)));
  CHECK(sym_equal(ch.extra[2], R * BC / rl * (d1 + d2) * (d2 - d3)));
  CHECK(sym_equal(ch.forces[0], z.tau(0) + z.tau(3)));
  CHECK(sym_equal(ch.forces[1], z.tau(1) + z.tau(3)));
  CHECK(sym_equal(ch.forces[2], z.tau(2) - z.tau(3)));
  // (65)-(66).
  const ex k2 = R * BC / (2 * rl * AC);
  const ex A2 = (3 * z.A + 4 * z.B - z.C) / (4 * AC * A2BC), C2 = (z.A + 4 * z.B - 3 * z.C) / (4 * AC * A2BC);
  const ex M1 = z.tau(0), M2 = z.tau(1), M3 = z.tau(2), M4 = z.tau(3);
  const std::vector<ex> q65 = {k2 * (d2 + d3) * (d2 - d3) + A2 * M1 - (A2 - C2) / 2 * (M2 - M3) + C2 * M4,
                               k2 * (d3 - 2 * d1 - d2) * (d2 - d3) + A2 * M2 - (A2 - C2) / 2 * (M1 - M4) + C2 * M3,
                               k2 * (d3 - 2 * d1 - d2) * (d2 - d3) + A2 * M3 + (A2 - C2) / 2 * (M1 - M4) + C2 * M2};
  CHECK(solves(ch, q65));
  std::vector<ex> wrong = q65;
  wrong[0] += k2 * d1 * d1;  // a perturbed claim is rejected
  CHECK_FALSE(solves(ch, wrong));
  // (67): phi4' = phi1' + phi2' - phi3', psi' = R/(2(rho+l)) (phi2' - phi3').
  CHECK(sym_equal(ch.W(3, 0) * d1 + ch.W(3, 1) * d2 + ch.W(3, 2) * d3, d1 + d2 - d3));
  CHECK(sym_equal(ch.P(2, 0) * d1 + ch.P(2, 1) * d2 + ch.P(2, 2) * d3, R / (2 * rl) * (d2 - d3)));
}

TEST_CASE("pseudo-inverse model of zeidis2019: Zeidis Eq. (36), (41)-(43), (46), (48), (50), (53)-(58)") {
  const Zeidis z;
  const ChaplyginEquations lag = derive_pseudoinverse(z.eq, false);
  const ChaplyginEquations nh = derive_pseudoinverse(z.eq, true);
  const ex R = z.R, rl = z.rho + z.l, psi = z.psi, s2 = GiNaC::sqrt(ex(2));
  const ex d1 = z.rate(0), d2 = z.rate(1), d3 = z.rate(2), d4 = z.rate(3);
  const ex M1 = z.tau(0), M2 = z.tau(1), M3 = z.tau(2), M4 = z.tau(3);
  // (36): V_xi = R/4 (phi1'+phi2'+phi3'+phi4'), V_eta = R/4 (-phi1'+phi2'+phi3'-phi4'), psi' = (58).
  CHECK(sym_equal(lag.P(0, 0) * d1 + lag.P(0, 1) * d2 + lag.P(0, 2) * d3 + lag.P(0, 3) * d4, R / 4 * (d1 + d2 + d3 + d4)));
  CHECK(sym_equal(lag.P(1, 0) * d1 + lag.P(1, 1) * d2 + lag.P(1, 2) * d3 + lag.P(1, 3) * d4, R / 4 * (-d1 + d2 + d3 - d4)));
  CHECK(sym_equal(lag.P(2, 0) * d1 + lag.P(2, 1) * d2 + lag.P(2, 2) * d3 + lag.P(2, 3) * d4, R / (4 * rl) * (-d1 + d2 - d3 + d4)));
  // (46): psi = R/(4(rho+l)) (-phi1 + phi2 - phi3 + phi4).
  CHECK(sym_equal(lag.integrable[0].second, R / (4 * rl) * (-z.angle(0) + z.angle(1) - z.angle(2) + z.angle(3))));
  // (48).
  CHECK(sym_equal(GiNaC::expand(lag.a[0]), GiNaC::expand(R / (2 * s2) * (cos(psi) + sin(psi)) / s2)));
  CHECK(sym_equal(GiNaC::expand(lag.b[1]), GiNaC::expand(R / (2 * s2) * (cos(psi) + sin(psi)) / s2)));
  // (50), with beta_14 and beta_23 corrected to R^2/(4 sqrt2 (rho+l)) sin(psi +- pi/4).
  const ex k8 = R * R / (8 * rl);
  CHECK(sym_equal(GiNaC::expand(nh.alpha(0, 1)), GiNaC::expand(-k8 * sin(psi))));
  CHECK(sym_equal(GiNaC::expand(nh.alpha(0, 2)), GiNaC::expand(-k8 * cos(psi))));
  CHECK(sym_equal(GiNaC::expand(nh.beta(0, 1)), GiNaC::expand(k8 * cos(psi))));
  CHECK(sym_equal(GiNaC::expand(nh.beta(0, 3)), GiNaC::expand(R * R / (4 * s2 * rl) * (sin(psi) + cos(psi)) / s2)));
  CHECK(sym_equal(GiNaC::expand(nh.beta(1, 2)), GiNaC::expand(R * R / (4 * s2 * rl) * (sin(psi) - cos(psi)) / s2)));
  CHECK_FALSE(sym_equal(GiNaC::expand(nh.beta(0, 3)), GiNaC::expand(R * R / (8 * rl) * (sin(psi) + cos(psi)) / s2)));
  // (41): T* of (38).
  const matrix M41{{z.A, -z.B, z.B, z.C}, {-z.B, z.A, z.C, z.B}, {z.B, z.C, z.A, -z.B}, {z.C, z.B, -z.B, z.A}};
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j) CHECK(sym_equal(lag.Mstar(i, j), M41(i, j)));
  // (42)-(43).
  const ex AC = z.A + z.C, Am = z.A - 2 * z.B - z.C, Ap = z.A + 2 * z.B - z.C;
  const ex A1 = (z.A * (z.A - z.C) - 2 * z.B * z.B) / (AC * Am * Ap), B1 = z.B / (Am * Ap),
           C1 = (z.C * (z.A - z.C) + 2 * z.B * z.B) / (AC * Am * Ap);
  CHECK(solves(lag, {A1 * M1 + B1 * (M2 - M3) - C1 * M4, A1 * M2 + B1 * (M1 - M4) - C1 * M3,
                      A1 * M3 + B1 * (M4 - M1) - C1 * M2, A1 * M4 + B1 * (M3 - M2) - C1 * M1}));
  // (53)-(54): P1 = P4 = -(m_s R^2/8) (phi2'+phi3') psi', P2 = P3 = (m_s R^2/8) (phi1'+phi4') psi'.
  const ex psid = R / (4 * rl) * (-d1 + d2 - d3 + d4), BC = z.B + z.C;
  CHECK(sym_equal(nh.extra[0], -BC * (d2 + d3) * psid));
  CHECK(sym_equal(nh.extra[1], BC * (d1 + d4) * psid));
  CHECK(sym_equal(nh.extra[2], BC * (d1 + d4) * psid));
  CHECK(sym_equal(nh.extra[3], -BC * (d2 + d3) * psid));
  CHECK(sym_equal(BC, z.ms * R * R / 8));
  // (56)-(57).
  const ex k1 = R * BC / (4 * rl * AC);
  CHECK(solves(nh, {k1 * (d2 + d3) * (-d1 + d2 - d3 + d4) + A1 * M1 + B1 * (M2 - M3) - C1 * M4,
                     k1 * (d1 + d4) * (d1 - d2 + d3 - d4) + A1 * M2 + B1 * (M1 - M4) - C1 * M3,
                     k1 * (d1 + d4) * (d1 - d2 + d3 - d4) + A1 * M3 + B1 * (M4 - M1) - C1 * M2,
                     k1 * (d2 + d3) * (-d1 + d2 - d3 + d4) + A1 * M4 + B1 * (M3 - M2) - C1 * M1}));
  // (69): A - 2B - C = J1.
  CHECK(sym_equal(Am, z.J1));
}

TEST_CASE("Chaplygin and quasi-velocity accelerations agree for random layouts n = 3..8") {
  for (int n = 3; n <= 8; ++n) {
    const Spec spec = numeric_spec(parse_spec_file(OMNIGEN_SOURCE_DIR "/tests/data/random" + std::to_string(n) + ".yaml"));
    const PlaneEquations eq = derive_plane(spec);
    const ChaplyginEquations ch = derive_chaplygin(spec, eq, {});
    GiNaC::exmap at = spec.parameter_values();
    const Vehicle& v = eq.vehicle;
    at[v.v1] = GiNaC::numeric(3, 10);
    at[v.v2] = GiNaC::numeric(-7, 10);
    at[v.omega] = GiNaC::numeric(11, 10);
    at[v.phi] = GiNaC::numeric(2, 5);
    for (int i = 0; i < n; ++i) at[v.wheels[static_cast<size_t>(i)].torque] = GiNaC::numeric(i % 3 - 1, 2 + i);
    // Numbers first, then the linear algebra: symbolic inverses of general layouts are needlessly large.
    auto num = [&](const matrix& M) { return GiNaC::ex_to<matrix>(GiNaC::evalf(M.subs(at))); };
    matrix tau(static_cast<unsigned>(n), 1);
    for (int i = 0; i < n; ++i) tau(static_cast<unsigned>(i), 0) = v.wheels[static_cast<size_t>(i)].torque;
    const matrix zdot = num(eq.qv.S).inverse().mul(num(eq.qv.X0).add(num(eq.qv.G).mul(num(tau))));
    // Chaplygin: qdot = independent wheel rates at z, then zdot = P qddot.
    GiNaC::exmap qd;
    for (size_t k = 0; k < 3; ++k) {
      const unsigned w = static_cast<unsigned>(ch.independent[k]);
      qd[ch.qdot[k]] = GiNaC::evalf((eq.qv.B(w, 0) * v.v1 + eq.qv.B(w, 1) * v.v2 + eq.qv.B(w, 2) * v.omega).subs(at));
    }
    matrix rhs(3, 1);
    for (unsigned s = 0; s < 3; ++s) rhs(s, 0) = GiNaC::evalf((ch.forces[s] - ch.extra[s]).subs(at).subs(qd));
    const matrix qdd_m = num(ch.Mstar).inverse().mul(rhs);
    const std::vector<ex> qdd = {qdd_m(0, 0), qdd_m(1, 0), qdd_m(2, 0)};
    for (unsigned a = 0; a < 3; ++a) {
      ex za = 0;
      for (unsigned k = 0; k < 3; ++k) za += ch.P(a, k) * qdd[k];
      const double d1 = evaluate(za.subs(at), at), d2 = evaluate(zdot(a, 0), at);
      INFO("n = ", n, " component ", a);
      CHECK(std::abs(d1 - d2) <= 1e-12 * (1 + std::abs(d2)));
    }
  }
}

TEST_CASE("independent-coordinate errors name the problem") {
  const Spec spec = parse_spec_file(OMNIGEN_SOURCE_DIR "/specs/zeidis2019.yaml");
  const PlaneEquations eq = derive_plane(spec);
  CHECK_THROWS_WITH_AS(derive_chaplygin(spec, eq, {"fl", "fr", "xx"}), doctest::Contains("unknown wheel 'xx'"), UserError);
  CHECK_THROWS_WITH_AS(derive_chaplygin(spec, eq, {"fl", "fr"}), doctest::Contains("expected three wheel names"), UserError);
  // A triple with a repeated wheel has two equal constraint rows.
  CHECK_THROWS_WITH_AS(derive_chaplygin(spec, eq, {"fl", "fl", "fr"}), doctest::Contains("dependent"), UserError);
  // The spec key: an unknown wheel is reported at its line.
  std::string text;
  {
    std::ifstream in(OMNIGEN_SOURCE_DIR "/specs/zeidis2019.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str() + "chaplygin: {independent: [fl, fr, zz]}\n";
  }
  CHECK_THROWS_WITH_AS(parse_spec_string(text, "z.yaml"), doctest::Contains("unknown wheel 'zz'"), UserError);
  CHECK_THROWS_WITH_AS(parse_spec_string(text.substr(0, text.rfind("chaplygin")) + "chaplygin: {independent: [fl]}\n", "z.yaml"),
                       doctest::Contains("three wheel names"), UserError);
  CHECK(parse_spec_string(text.substr(0, text.rfind("chaplygin")) + "chaplygin: {independent: [fl, fr, rl]}\n", "z.yaml")
            .chaplygin_independent.size() == 3);
}
