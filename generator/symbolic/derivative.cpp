#include "symbolic/derivative.hpp"

namespace omnigen {

using GiNaC::ex;

ex derivative(const ex& e, const GiNaC::symbol& s) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) return e.diff(s);  // by serial, as GiNaC does (a realsymbol sliced to a symbol is still s)
  if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) return 0;
  if (GiNaC::is_a<GiNaC::add>(e)) {
    GiNaC::exvector terms;
    for (size_t i = 0; i < e.nops(); ++i) {
      ex d = derivative(e.op(i), s);
      if (!d.is_zero()) terms.push_back(std::move(d));
    }
    return GiNaC::add(terms);
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {  // product rule over the factors that contain s
    GiNaC::exvector terms;
    const size_t n = e.nops();
    for (size_t i = 0; i < n; ++i) {
      ex d = derivative(e.op(i), s);
      if (d.is_zero()) continue;
      GiNaC::exvector factors;
      factors.reserve(n);
      for (size_t j = 0; j < n; ++j) factors.push_back(j == i ? d : e.op(j));
      terms.push_back(GiNaC::mul(factors));
    }
    return GiNaC::add(terms);
  }
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
    const ex d = derivative(e.op(0), s);
    if (d.is_zero()) return 0;
    return e.op(1) * GiNaC::pow(e.op(0), e.op(1) - 1) * d;
  }
  if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1 && (is_ex_the_function(e, GiNaC::sin) || is_ex_the_function(e, GiNaC::cos))) {
    const ex d = derivative(e.op(0), s);
    if (d.is_zero()) return 0;
    return (is_ex_the_function(e, GiNaC::sin) ? GiNaC::cos(e.op(0)) : -GiNaC::sin(e.op(0))) * d;
  }
  return e.diff(s);
}

}  // namespace omnigen
