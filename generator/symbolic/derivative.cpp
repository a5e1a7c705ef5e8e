#include "symbolic/derivative.hpp"

#include "symbolic/kind.hpp"

namespace omnigen {

using GiNaC::ex;

ex derivative(const ex& e, const GiNaC::symbol& s) {
  switch (kind_of(e)) {
    case Kind::Symbol: return e.diff(s);  // by serial, as GiNaC does (a realsymbol sliced to a symbol is still s)
    case Kind::Numeric:
    case Kind::Constant: return 0;
    case Kind::Add: {
      GiNaC::exvector terms;
      for (const ex& t : e) {
        ex d = derivative(t, s);
        if (!d.is_zero()) terms.push_back(std::move(d));
      }
      return GiNaC::add(terms);
    }
    case Kind::Mul: {  // product rule over the factors that contain s
      const GiNaC::exvector factors(e.begin(), e.end());  // op(i) of a product builds each power anew
      GiNaC::exvector terms;
      for (size_t i = 0; i < factors.size(); ++i) {
        ex d = derivative(factors[i], s);
        if (d.is_zero()) continue;
        GiNaC::exvector term = factors;
        term[i] = std::move(d);
        terms.push_back(GiNaC::mul(term));
      }
      return GiNaC::add(terms);
    }
    case Kind::Power:
      if (GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
        const ex d = derivative(e.op(0), s);
        if (d.is_zero()) return 0;
        return e.op(1) * GiNaC::pow(e.op(0), e.op(1) - 1) * d;
      }
      break;
    case Kind::Function:
      if (e.nops() == 1 && (is_ex_the_function(e, GiNaC::sin) || is_ex_the_function(e, GiNaC::cos))) {
        const ex d = derivative(e.op(0), s);
        if (d.is_zero()) return 0;
        return (is_ex_the_function(e, GiNaC::sin) ? GiNaC::cos(e.op(0)) : -GiNaC::sin(e.op(0))) * d;
      }
      break;
    case Kind::Other: break;
  }
  return e.diff(s);
}

}  // namespace omnigen
