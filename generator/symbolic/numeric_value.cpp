#include "symbolic/numeric_value.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "spec/spec.hpp"
#include "symbolic/kind.hpp"

namespace omnigen {

using GiNaC::ex;

NumericValue::NumericValue(const GiNaC::exmap& values) : values_(values) {
  std::unordered_map<std::string, int> uses;
  for (const auto& [s, v] : values)
    if (GiNaC::is_a<GiNaC::symbol>(s)) ++uses[GiNaC::ex_to<GiNaC::symbol>(s).get_name()];
  // A name shared by two symbols is looked up in the map itself (by serial), never by name.
  for (const auto& [s, v] : values)
    if (GiNaC::is_a<GiNaC::symbol>(s) && uses[GiNaC::ex_to<GiNaC::symbol>(s).get_name()] == 1) {
      const bool number = GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real();
      by_name_.emplace(GiNaC::ex_to<GiNaC::symbol>(s).get_name(),
                       std::make_pair(s, number ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : evaluate(v, values)));
    }
}

double NumericValue::operator()(const ex& e) const {
  switch (kind_of(e)) {
    case Kind::Numeric: {
      const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
      if (!n.is_real()) break;
      return n.to_double();
    }
    case Kind::Symbol:
      if (const auto it = by_name_.find(GiNaC::ex_to<GiNaC::symbol>(e).get_name()); it != by_name_.end() && e.is_equal(it->second.first))
        return it->second.second;
      break;
    case Kind::Add: {
      double s = 0;
      for (const ex& t : e) s += (*this)(t);
      return s;
    }
    case Kind::Mul: {
      double p = 1;
      for (const ex& f : e) p *= (*this)(f);
      return p;
    }
    case Kind::Power: {
      const double b = (*this)(e.op(0));
      if (GiNaC::is_a<GiNaC::numeric>(e.op(1)) && GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer())
        return std::pow(b, GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double());
      const double x = (*this)(e.op(1));
      if (b < 0) break;  // a complex value: GiNaC says so
      return std::pow(b, x);
    }
    case Kind::Function:
      if (e.nops() == 1) {
        const std::string& f = GiNaC::ex_to<GiNaC::function>(e).get_name();
        const double a = (*this)(e.op(0));
        if (f == "sin") return std::sin(a);
        if (f == "cos") return std::cos(a);
        if (f == "tan") return std::tan(a);
        if (f == "exp") return std::exp(a);
        if (f == "tanh") return std::tanh(a);
        if (f == "atan") return std::atan(a);
        if (f == "abs") return std::abs(a);
        if (f == "log" && a > 0) return std::log(a);
      }
      break;
    case Kind::Constant: return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double();  // Pi, Euler, Catalan
    case Kind::Other: break;
  }
  return evaluate(e, values_);
}

}  // namespace omnigen
