// CoefficientHoister (generator/emit/coefficients.cpp): the rewritten outputs equal the originals once the new
// constants and the state-part locals are substituted back (exact, GiNaC), each term carries at most one constant,
// and equal coefficients (up to a number) share one constant.
#include <doctest/doctest.h>

#include <ginac/ginac.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "emit/coefficients.hpp"
#include "symbolic/symbols.hpp"

using GiNaC::ex;
using omnigen::sym;
using omnigen::emit::CoefficientHoister;

namespace {

// Substitutes the locals, then the new constants (last first: a constant may use earlier ones).
ex expand_back(const ex& e, const std::vector<std::pair<std::string, ex>>& locals, const CoefficientHoister& h) {
  ex r = e;
  for (auto it = locals.rbegin(); it != locals.rend(); ++it) r = r.subs(sym(it->first) == it->second);
  const auto& cs = h.new_constants();
  for (auto it = cs.rbegin(); it != cs.rend(); ++it) r = r.subs(sym(it->first) == it->second);
  return GiNaC::expand(r);
}

// The number of prepared-constant factors (names starting with c_) in each term of the expanded sum, at most.
int constants_per_term(const ex& e) {
  const ex x = GiNaC::expand(e);
  const GiNaC::exvector terms = GiNaC::is_a<GiNaC::add>(x) ? GiNaC::exvector(x.begin(), x.end()) : GiNaC::exvector{x};
  int most = 0;
  for (const ex& t : terms) {
    int k = 0;
    for (auto it = t.preorder_begin(); it != t.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it) && GiNaC::ex_to<GiNaC::symbol>(*it).get_name().rfind("c_", 0) == 0) ++k;
    most = std::max(most, k);
  }
  return most;
}

}  // namespace

TEST_CASE("coefficients: hoisted constants and state parts give back the outputs exactly") {
  const ex a = sym("c_a"), b = sym("c_b"), g = sym("c_g"), v = sym("v1"), w = sym("omega"), u1 = sym("tau_1"),
           u2 = sym("tau_2"), phi = sym("phi");
  // A row of the shape of S^-1 (K(z, P z) + G tau), and its derivative by omega.
  const ex row = a * b * v * w + g * b * v * w - a * u1 - a * u2 + 3 * w + a * a * w * w + b * GiNaC::cos(phi) * v + 7;
  const ex d_row = GiNaC::diff(row, GiNaC::ex_to<GiNaC::symbol>(w));
  CoefficientHoister h({"c_a", "c_b", "c_g"}, "coef");
  std::vector<std::pair<std::string, ex>> locals;
  h.begin_routine();
  const ex r1 = h.collect(row, locals);
  const ex r2 = h.collect(d_row, locals);

  CHECK((expand_back(r1, locals, h) - GiNaC::expand(row)).is_zero());
  CHECK((expand_back(r2, locals, h) - GiNaC::expand(d_row)).is_zero());
  // a b v w + g b v w is one constant times one state part; a tau_1 + a tau_2 one multiply by c_a.
  CHECK(constants_per_term(r1) == 1);
  CHECK(constants_per_term(r2) == 1);
  CHECK(GiNaC::expand(r1).nops() == 6);  // K0 sp(v w) - c_a sp(tau_1 + tau_2) + 3 w + K1 w^2 + c_b sp(cos v) + 7
  // New constants: K0 = a b + g b, K1 = a^2 (from row), 2 K1 (from d_row: d/dw of K1 w^2), and d_row reuses K0.
  REQUIRE(h.new_constants().size() == 3);
  const auto& cs = h.new_constants();
  int doubled = 0;  // a constant 2 K with K = c_a^2 another one
  for (const auto& [name, value] : cs)
    for (const auto& [name2, value2] : cs)
      doubled += (value2 - a * a).is_zero() && (value - 2 * sym(name2)).is_zero();
  CHECK(doubled == 1);
  // The state parts are shared: v w, tau_1 + tau_2 and cos(phi) v are named once each.
  CHECK(locals.size() == 3);
}

TEST_CASE("coefficients: a number or a plain constant stays as it is") {
  const ex a = sym("c_a"), v = sym("v1"), w = sym("omega");
  CoefficientHoister h({"c_a"}, "coef");
  std::vector<std::pair<std::string, ex>> locals;
  h.begin_routine();
  CHECK((h.collect(-a * v + 2 * w, locals) - (-a * v + 2 * w)).is_zero());
  CHECK(h.collect(ex(5), locals).is_equal(5));
  CHECK(h.new_constants().empty());
  CHECK(locals.empty());
}
