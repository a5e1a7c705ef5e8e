// The regressor's base parameters of zeidis2019 against Zeidis & Zimmermann 2019: only m_s = m0 + 4 m1,
// J_C = J0 + 4 (J2 + m1 (rho^2 + l^2)) (after Eq. 29) and J1 enter the equations (through A, B, C of Eq. 39).
#include <doctest/doctest.h>

#include "formalism/regressor.hpp"
#include "spec/spec.hpp"
#include "support/symbolic.hpp"
#include "symbolic/symbols.hpp"

using namespace omnigen;
using GiNaC::ex;

TEST_CASE("zeidis2019 base parameters are m_s, J_C and J1 of Zeidis Eq. (29), (39)") {
  const Spec spec = parse_spec_file(OMNIGEN_SOURCE_DIR "/specs/zeidis2019.yaml");
  const PlaneEquations eq = derive_plane(spec);
  const Regressor reg = derive_regressor(spec, eq, {});
  const ex m0 = sym("m0"), J0 = sym("J0"), m1 = sym("m1"), J1 = sym("J1"), J2 = sym("J2"), rho = sym("rho"), l = sym("l");
  REQUIRE(reg.theta.size() == 5);  // m0, J0, m1, J1, J2: geometry R, rho, l is not in theta
  REQUIRE(reg.base.size() == 3);
  const ex ms = m0 + 4 * m1, JC = J0 + 4 * (J2 + m1 * (rho * rho + l * l));
  CHECK(test::sym_equal(reg.base[0], ms));
  CHECK(test::sym_equal(reg.base[1], JC));
  CHECK(test::sym_equal(reg.base[2], J1));

  // Independently of the base-parameter search: written in (m_s, J_C, J1, m1, J2), Y theta no longer depends on
  // m1 and J2, i.e. the equations see only the three combinations.
  GiNaC::symbol Ms("Ms"), Jc("Jc");
  const GiNaC::exmap to_base = {{m0, Ms - 4 * m1}, {J0, Jc - 4 * (J2 + m1 * (rho * rho + l * l))}};
  bool ms_enters = false, jc_enters = false;
  for (unsigned a = 0; a < 3; ++a) {
    ex y = 0;
    for (unsigned j = 0; j < 5; ++j) y += reg.Y(a, j) * reg.theta[j];
    y = GiNaC::expand(y.subs(to_base));
    CHECK(GiNaC::normal(y.diff(GiNaC::ex_to<GiNaC::symbol>(m1))).is_zero());
    CHECK(GiNaC::normal(y.diff(GiNaC::ex_to<GiNaC::symbol>(J2))).is_zero());
    ms_enters = ms_enters || !GiNaC::normal(y.diff(Ms)).is_zero();  // the force equations
    jc_enters = jc_enters || !GiNaC::normal(y.diff(Jc)).is_zero();  // the torque equation
  }
  CHECK(ms_enters);
  CHECK(jc_enters);
  CHECK(reg.base_formulas[0] == "m0 + 4*m1");
  CHECK(reg.base_formulas[2] == "J1");
}

TEST_CASE("a centre-of-mass offset separates platform and wheel masses (omni4_x: four base parameters)") {
  // com = (cx, 0) puts m0 cx and m0 cx^2 into S, which the wheel mass does not have: m0 and mw separate.
  const Spec spec = parse_spec_file(OMNIGEN_SOURCE_DIR "/specs/omni4_x.yaml");
  const Regressor reg = derive_regressor(spec, derive_plane(spec), {});
  REQUIRE(reg.base.size() == 4);
  const ex J0 = sym("J0"), Jd = sym("Jd");
  CHECK(test::sym_equal(reg.base[1], J0 + 4 * Jd));
}
