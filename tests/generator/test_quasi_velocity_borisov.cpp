// The derived quasi-velocity equations equal Borisov, Kilin, Mamaev (2015) Eq. (2.3) and (2.2), symbolically,
// for general layouts (every position, angle, radius, mass and inertia a free parameter, centre of mass offset).
// Mapping (docs/findings.md section 1): alpha_i = -a_i, s_i = cos gamma_i, h_i = r_i, M_i = tau_i.
#include <doctest/doctest.h>

#include <cmath>

#include "formalism/plane.hpp"
#include "spec/spec.hpp"
#include "support/symbolic.hpp"
#include "symbolic/symbols.hpp"

using namespace omnigen;
using GiNaC::ex;
using GiNaC::matrix;
using omnigen::test::sym_equal;

namespace {

// A spec whose every number is a parameter (values only for validation); wheel i sits near angle 2 pi i / n.
std::string general_spec(int n) {
  std::string s = "name: general" + std::to_string(n) + "\nparameters:\n  m0: 5\n  I0: 0.4\n  cx: 0.03\n  cy: -0.02\n";
  for (int i = 0; i < n; ++i) {
    const std::string k = std::to_string(i);
    const double ang = 6.283185307179586 * i / n;
    s += "  px" + k + ": " + std::to_string(0.3 * std::cos(ang)) + "\n";
    s += "  py" + k + ": " + std::to_string(0.3 * std::sin(ang)) + "\n";
    s += "  beta" + k + ": " + std::to_string(ang + 1.5707963) + "\n";
    s += "  gam" + k + ": " + std::to_string(0.2 * (i % 3) - 0.2) + "\n";
    s += "  h" + k + ": 0.05\n  mw" + k + ": 0.5\n  Ia" + k + ": 0.001\n  Id" + k + ": 0.0005\n";
  }
  s += "platform: {mass: m0, inertia: I0, com: [cx, cy]}\nwheels:\n";
  for (int i = 0; i < n; ++i) {
    const std::string k = std::to_string(i);
    s += "  - {name: w" + k + ", position: [px" + k + ", py" + k + "], drive_angle: beta" + k + ", roller_angle: gam" + k +
         ", radius: h" + k + ", mass: mw" + k + ", inertia_axial: Ia" + k + ", inertia_diametral: Id" + k + "}\n";
  }
  return s;
}

void check_against_eq_2_3(int n) {
  const Spec spec = parse_spec_string(general_spec(n), "general.yaml");
  const PlaneEquations eq = derive_plane(spec);
  const Vehicle& v = eq.vehicle;

  // Borisov's totals from the spec, written independently of build_vehicle (Sec. 2, after T_i).
  ex m = sym("m0"), I = sym("I0") + sym("m0") * (pow(sym("cx"), 2) + pow(sym("cy"), 2));
  ex mrx = sym("m0") * sym("cx"), mry = sym("m0") * sym("cy");
  // Per wheel: alpha_i, s_i, h_i, I_i, r_i.
  std::vector<matrix> alpha, r;
  std::vector<ex> s, h, Ii;
  for (int i = 0; i < n; ++i) {
    const std::string k = std::to_string(i);
    const ex beta = sym("beta" + k), gam = sym("gam" + k);
    const ex tx = cos(beta), ty = sin(beta), nx = -sin(beta), ny = cos(beta);
    const ex ax = cos(gam) * tx + sin(gam) * nx, ay = cos(gam) * ty + sin(gam) * ny;
    alpha.push_back(matrix{{-ax}, {-ay}});
    s.push_back(cos(gam));
    h.push_back(sym("h" + k));
    Ii.push_back(sym("Ia" + k));
    r.push_back(matrix{{sym("px" + k)}, {sym("py" + k)}});
    m += sym("mw" + k);
    I += sym("mw" + k) * (pow(sym("px" + k), 2) + pow(sym("py" + k), 2)) + sym("Id" + k);
    mrx += sym("mw" + k) * sym("px" + k);
    mry += sym("mw" + k) * sym("py" + k);
  }
  const matrix rc{{mrx / m}, {mry / m}};
  const matrix J{{0, -1}, {1, 0}};
  auto dot = [](const matrix& a, const matrix& b) { return a(0, 0) * b(0, 0) + a(1, 0) * b(1, 0); };

  matrix Gamma(2, 2), Rv(2, 1);
  ex Ihat = I;
  for (int i = 0; i < n; ++i) {
    const ex c = Ii[i] / (s[i] * s[i] * h[i] * h[i]);
    const ex Jra = dot(J.mul(r[i]), alpha[i]);
    Gamma = Gamma.add(alpha[i].mul(alpha[i].transpose()).mul_scalar(c));
    Rv = Rv.add(alpha[i].mul_scalar(c * Jra / m));
    Ihat += c * Jra * Jra;
  }
  const matrix Jrc_R = J.mul(rc).add(Rv);
  const matrix Sb{{Gamma(0, 0) + m, Gamma(0, 1), m * Jrc_R(0, 0)},
                  {Gamma(1, 0), Gamma(1, 1) + m, m * Jrc_R(1, 0)},
                  {m * Jrc_R(0, 0), m * Jrc_R(1, 0), Ihat}};
  const ex v1 = v.v1, v2 = v.v2, w = v.omega;
  const matrix vv{{v1}, {v2}};
  // Left-hand velocity terms of (2.3), moved to the right: X0 = -(m w J (v + w J r_c), m w (v, r_c)).
  const matrix lin = J.mul(vv.add(J.mul(rc).mul_scalar(w))).mul_scalar(m * w);
  const ex X0b[3] = {-lin(0, 0), -lin(1, 0), -m * w * dot(vv, rc)};
  // Right-hand side: -sum mu_i (alpha_i, (J r_i, alpha_i)), mu_i = M_i / (s_i h_i).
  ex Gb[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const ex mu = v.wheels[i].torque / (s[i] * h[i]);
    Gb[0] += -mu * alpha[i](0, 0);
    Gb[1] += -mu * alpha[i](1, 0);
    Gb[2] += -mu * dot(J.mul(r[i]), alpha[i]);
  }
  int errors = 0;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b)
      if (!sym_equal(eq.qv.S(a, b), Sb(a, b))) { ++errors; MESSAGE("S(", a, ",", b, ") differs from Eq. 2.3"); }
    if (!sym_equal(eq.qv.X0(a, 0), X0b[a])) { ++errors; MESSAGE("X0(", a, ") differs from Eq. 2.3"); }
    ex Gtau = 0;
    for (int i = 0; i < n; ++i) Gtau += eq.qv.G(a, i) * v.wheels[i].torque;
    if (!sym_equal(Gtau, Gb[a])) { ++errors; MESSAGE("G tau (", a, ") differs from Eq. 2.3"); }
  }
  // Reactions, Eq. (2.2): lambda_i = -I_i/(s_i h_i) (vdot + wdot J r_i, alpha_i) - M_i.
  const GiNaC::realsymbol dv1("dv1"), dv2("dv2"), dw("dw");
  for (int i = 0; i < n; ++i) {
    const matrix acc = matrix{{dv1}, {dv2}}.add(J.mul(r[i]).mul_scalar(dw));
    const ex lam_b = -Ii[i] / (s[i] * h[i]) * dot(acc, alpha[i]) - v.wheels[i].torque;
    const ex lam = eq.qv.L(i, 0) * dv1 + eq.qv.L(i, 1) * dv2 + eq.qv.L(i, 2) * dw - v.wheels[i].torque;
    if (!sym_equal(lam, lam_b)) { ++errors; MESSAGE("lambda_", i, " differs from Eq. 2.2"); }
  }
  // Constraint (2.1): rate_i = -(v + w J r_i, alpha_i) / (s_i h_i).
  for (int i = 0; i < n; ++i) {
    const ex rate_b = -dot(vv.add(J.mul(r[i]).mul_scalar(w)), alpha[i]) / (s[i] * h[i]);
    const ex rate = eq.qv.B(i, 0) * v1 + eq.qv.B(i, 1) * v2 + eq.qv.B(i, 2) * w;
    if (!sym_equal(rate, rate_b)) { ++errors; MESSAGE("rate_", i, " differs from Eq. 2.1"); }
  }
  CHECK(errors == 0);
}

}  // namespace

TEST_CASE("quasi-velocity equations equal Borisov Eq. 2.3 for three general wheels") { check_against_eq_2_3(3); }
TEST_CASE("quasi-velocity equations equal Borisov Eq. 2.3 for four general wheels") { check_against_eq_2_3(4); }

TEST_CASE("a deliberately wrong reference is detected (the comparison can fail)") {
  const Spec spec = parse_spec_string(general_spec(3), "general.yaml");
  const PlaneEquations eq = derive_plane(spec);
  // Dropping the wheel inertia term Gamma from S must be seen as a difference.
  CHECK_FALSE(sym_equal(eq.qv.S(0, 0), eq.vehicle.mass));
}
