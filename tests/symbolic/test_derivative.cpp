// derivative(), gradient() and NumericValue against GiNaC itself: GiNaC's own diff() (a different implementation:
// it differentiates every factor and goes through function::derivative) must give the same partials up to its
// canonical form, checked as expand(ours - diff) == 0; NumericValue must give GiNaC's evalf(subs) to rounding.
#include <doctest/doctest.h>

#include <ginac/ginac.h>

#include <cmath>
#include <string>
#include <vector>

#include "symbolic/derivative.hpp"
#include "symbolic/numeric_value.hpp"

using namespace GiNaC;

namespace {

// Expressions of the shapes the generator differentiates: expanded polynomials in velocities with trigonometric
// and rational coefficients, products of sums, powers (negative, fractional), functions of functions, and a
// function derivative() leaves to GiNaC (atan, exp).
std::vector<ex> expressions(const symbol& a, const symbol& b, const symbol& c, const symbol& phi) {
  return {ex(3),
          a,
          a * b * c,
          expand(pow(a + b * cos(phi) - c, 3)),
          (a + b) * (b - c) * sin(phi),
          pow(a * b + c, -2),
          sqrt(a * a + b * b),
          sin(a * cos(b + phi)) * c,
          cos(phi) * cos(phi) * a - sin(phi) * b * b + numeric(7, 3) * c,
          atan(a * b) + exp(c * phi),
          pow(a, b) * c,
          a / (b + c * sin(Pi / 32)),
          expand((a * cos(phi) - b * sin(phi)) * (c + a * b * phi))};
}

}  // namespace

TEST_CASE("derivative and gradient equal GiNaC's diff") {
  const symbol a("a"), b("b"), c("c"), phi("phi"), unused("unused");
  const realsymbol ra("a");  // the same name as a, another symbol: never a's partial
  const std::vector<symbol> wrt = {a, phi, b, unused, c};
  int nonzero = 0;
  for (const ex& e : expressions(a, b, c, phi)) {
    CAPTURE(e);
    const std::vector<ex> g = omnigen::gradient(e + ra * b, wrt);
    REQUIRE(g.size() == wrt.size());
    for (size_t k = 0; k < wrt.size(); ++k) {
      const ex reference = (e + ra * b).diff(wrt[k]);
      CAPTURE(wrt[k]);
      CHECK(expand(omnigen::derivative(e + ra * b, wrt[k]) - reference).is_zero());
      CHECK(expand(g[k] - reference).is_zero());
      nonzero += !reference.is_zero();
    }
    CHECK(omnigen::gradient(e, {ex_to<symbol>(ra)}).at(0).is_zero());
  }
  CHECK(nonzero > 30);  // the cases do exercise the rules
}

TEST_CASE("gradient builds the same expressions as derivative") {
  // The emitted code depends on the expressions' form, not only their value: both must give identical trees.
  const symbol a("a"), b("b"), c("c"), phi("phi");
  const std::vector<symbol> wrt = {c, b, a, phi};
  for (const ex& e : expressions(a, b, c, phi)) {
    const std::vector<ex> g = omnigen::gradient(e, wrt);
    for (size_t k = 0; k < wrt.size(); ++k) CHECK(g[k].is_equal(omnigen::derivative(e, wrt[k])));
  }
}

TEST_CASE("NumericValue equals GiNaC's evalf of the substituted expression") {
  const realsymbol a("a"), b("b"), c("c"), phi("phi");
  const exmap values = {{a, numeric(3, 7)}, {b, numeric("-1.2345678901234567")}, {c, numeric(2)}, {phi, numeric(11, 10)}};
  const omnigen::NumericValue value(values);
  for (const ex& e : expressions(a, b, c, phi)) {
    CAPTURE(e);
    const ex ref = evalf(e.subs(values));
    if (!is_a<numeric>(ref) || !ex_to<numeric>(ref).is_real()) {  // pow(a, b) with a < 0 ... here a > 0: all real
      CHECK_THROWS(value(e));
      continue;
    }
    const double r = ex_to<numeric>(ref).to_double();
    // A few roundings of double arithmetic per node against GiNaC's 17 digits: 1e-14 relative is ample.
    CHECK(std::abs(value(e) - r) <= 1e-14 * std::max(1.0, std::abs(r)));
  }
  // A symbol without a value, or a complex value, is refused as evaluate() refuses it.
  CHECK_THROWS(value(a * symbol("free")));
  CHECK_THROWS(value(pow(b, numeric(1, 2))));
}

TEST_CASE("gradient by symbols sliced from the expressions' realsymbols, as the generator calls it") {
  // The generator's expressions hold realsymbols (symbolic/symbols.hpp) and its callers pass them as GiNaC::symbol
  // copies: every rule must find them by serial, also inside functions derivative() leaves to GiNaC (tanh of a
  // wheel's rate in Coulomb friction, atan, exp). The first gradient() lost those partials (has() never matches).
  const realsymbol a("a"), b("b"), c("c"), phi("phi");
  const std::vector<symbol> wrt = {ex_to<symbol>(ex(a)), ex_to<symbol>(ex(phi)), ex_to<symbol>(ex(b)), ex_to<symbol>(ex(c))};
  std::vector<ex> cases = expressions(a, b, c, phi);
  cases.push_back(-c * tanh((a * cos(phi) + b) / 20) + 3 * b);
  cases.push_back(tanh(a) * tanh(b * c));
  int nonzero = 0;
  for (const ex& e : cases) {
    CAPTURE(e);
    const std::vector<ex> g = omnigen::gradient(e, wrt);
    for (size_t k = 0; k < wrt.size(); ++k) {
      const ex reference = e.diff(wrt[k]);  // GiNaC's diff matches by serial
      CAPTURE(wrt[k]);
      CHECK(expand(g[k] - reference).is_zero());
      nonzero += !reference.is_zero();
    }
  }
  CHECK(nonzero > 35);
}
