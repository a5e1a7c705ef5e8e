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
      if (terms.empty()) return 0;
      return terms.size() == 1 ? terms[0] : GiNaC::add(terms);
    }
    case Kind::Mul: {  // product rule over the factors that contain s
      GiNaC::exvector factors, terms;  // factors: taken once, at the first that contains s (op(i) rebuilds powers)
      size_t i = 0;
      for (const ex& f : e) {
        ex d = derivative(f, s);
        if (!d.is_zero()) {
          if (factors.empty()) factors.assign(e.begin(), e.end());
          GiNaC::exvector term = factors;
          term[i] = std::move(d);
          terms.push_back(GiNaC::mul(term));
        }
        ++i;
      }
      if (terms.empty()) return 0;
      return terms.size() == 1 ? terms[0] : GiNaC::add(terms);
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
