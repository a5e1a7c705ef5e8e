// zeidis2019 against Zeidis & Zimmermann (2019): the rolling constraints are their Eq. (11) and (12), and the
// kinetic energy with the pseudo-inverse substitution (36) gives Eq. (38) with the A, B, C of Eq. (39).
#include <doctest/doctest.h>

#include "formalism/plane.hpp"
#include "spec/spec.hpp"
#include "support/symbolic.hpp"
#include "symbolic/symbols.hpp"

using namespace omnigen;
using GiNaC::ex;
using GiNaC::matrix;
using omnigen::test::sym_equal;

namespace {
PlaneEquations zeidis() {
  static const PlaneEquations eq = derive_plane(parse_spec_file(OMNIGEN_SOURCE_DIR "/specs/zeidis2019.yaml"));
  return eq;
}
}  // namespace

TEST_CASE("zeidis2019 constraints are Zeidis Eq. (11)") {
  const PlaneEquations eq = zeidis();
  const ex R = sym("R"), rho = sym("rho"), l = sym("l");
  // R phi_i' = V_xi -+ V_eta -+ (rho + l) psi'  (rows fl, fr, rl, rr)
  const int sv[4] = {-1, 1, 1, -1}, sw[4] = {-1, 1, -1, 1};
  for (int i = 0; i < 4; ++i) {
    CHECK(sym_equal(R * eq.qv.B(i, 0), 1));
    CHECK(sym_equal(R * eq.qv.B(i, 1), sv[i]));
    CHECK(sym_equal(R * eq.qv.B(i, 2), sw[i] * (rho + l)));
  }
}

TEST_CASE("zeidis2019 constraints solve to Zeidis Eq. (12)") {
  const PlaneEquations eq = zeidis();
  const ex R = sym("R"), rho = sym("rho"), l = sym("l");
  const Vehicle& v = eq.vehicle;
  ex rate[4];
  for (int i = 0; i < 4; ++i) rate[i] = eq.qv.B(i, 0) * v.v1 + eq.qv.B(i, 1) * v.v2 + eq.qv.B(i, 2) * v.omega;
  CHECK(sym_equal(R / 2 * (rate[0] + rate[1]), v.v1));
  CHECK(sym_equal(R / 2 * (rate[2] - rate[0]), v.v2));
  CHECK(sym_equal(R / (2 * (rho + l)) * (rate[1] - rate[2]), v.omega));
  CHECK(sym_equal(rate[0] + rate[1], rate[2] + rate[3]));
}

TEST_CASE("zeidis2019 kinetic energy with the pseudo-inverse (36) gives Zeidis Eq. (38)-(39)") {
  const PlaneEquations eq = zeidis();
  const Vehicle& v = eq.vehicle;
  const ex R = sym("R"), rho = sym("rho"), l = sym("l"), J1 = sym("J1");
  const ex ms = sym("m0") + 4 * sym("m1");
  const ex JC = sym("J0") + 4 * (sym("J2") + sym("m1") * (rho * rho + l * l));
  // Eq. (36): (V_xi, V_eta, psi') = B^+ phi', B^+ = (B^T B)^-1 B^T.
  const matrix& B = eq.qv.B;
  const matrix Bp = B.transpose().mul(B).inverse().mul(B.transpose());
  std::vector<GiNaC::realsymbol> dphi = {GiNaC::realsymbol("d1"), GiNaC::realsymbol("d2"), GiNaC::realsymbol("d3"),
                                         GiNaC::realsymbol("d4")};
  matrix q(4, 1);
  for (int i = 0; i < 4; ++i) q(i, 0) = dphi[i];
  const matrix z = Bp.mul(q);
  GiNaC::exmap sub = {{v.v1, z(0, 0)}, {v.v2, z(1, 0)}, {v.omega, z(2, 0)}};
  for (int i = 0; i < 4; ++i) sub[v.wheels[i].rate] = dphi[i];
  const ex Tstar = v.kinetic_energy.subs(sub);
  const ex A = ms * R * R / 8 + JC * R * R / (16 * pow(rho + l, 2)) + J1;
  const ex Bc = JC * R * R / (16 * pow(rho + l, 2));
  const ex C = ms * R * R / 8 - JC * R * R / (16 * pow(rho + l, 2));
  const ex T38 = A / 2 * (dphi[0] * dphi[0] + dphi[1] * dphi[1] + dphi[2] * dphi[2] + dphi[3] * dphi[3]) -
                 Bc * (dphi[0] * dphi[1] - dphi[0] * dphi[2] - dphi[1] * dphi[3] + dphi[2] * dphi[3]) +
                 C * (dphi[0] * dphi[3] + dphi[1] * dphi[2]);
  CHECK(sym_equal(Tstar, T38));
  // The totals of Zeidis (after Eq. 29): m_s and J_C.
  CHECK(sym_equal(v.mass, ms));
  CHECK(sym_equal(v.inertia_O, JC));
}
