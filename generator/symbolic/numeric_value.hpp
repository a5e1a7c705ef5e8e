// The value in double precision of expressions in the spec's parameters, by one walk of each expression with the
// parameters' values looked up by name. For numeric decisions only (ranks, dependence of columns): GiNaC's
// evalf(e.subs(values)) rebuilds e with every parameter substituted (a search of the whole map per symbol) and
// then evaluates in CLN's arbitrary precision; on the 64-wheel ring's regressor (1,065 small entries) that was a
// tenth of the whole derivation. Where a value is printed (a header's default parameters) evaluate() stays exact.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <unordered_map>
#include <utility>

namespace omnigen {

class NumericValue {
 public:
  explicit NumericValue(const GiNaC::exmap& values);  // symbol -> its value (a number or a constant expression)
  // The value of e; a part this walk does not know (a function other than sin, cos, tan, exp, log, atan, abs,
  // tanh) is evaluated by GiNaC. Throws std::runtime_error as evaluate() does when e is not a real number.
  double operator()(const GiNaC::ex& e) const;

 private:
  std::unordered_map<std::string, std::pair<GiNaC::ex, double>> by_name_;  // name -> its symbol, its value
  const GiNaC::exmap& values_;
};

}  // namespace omnigen
