#include "symbolic/derivative.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>

#include "symbolic/kind.hpp"
#include "symbolic/symbols.hpp"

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

namespace {

// A sparse gradient: (index in wrt, partial), sorted by index, no zero partials.
using Partials = std::vector<std::pair<size_t, GiNaC::ex>>;

struct GradientWalk {
  const std::vector<GiNaC::symbol>& wrt;
  std::unordered_multimap<std::string, size_t> index;  // wrt by name

  // The terms of a sum of sparse gradients, summed per index in the order given (as derivative() sums them).
  static Partials sum(std::vector<Partials>&& parts) {
    std::map<size_t, GiNaC::exvector> terms;
    for (Partials& p : parts)
      for (auto& [k, d] : p) terms[k].push_back(std::move(d));
    Partials out;
    for (auto& [k, t] : terms)
      if (GiNaC::ex d = t.size() == 1 ? t[0] : GiNaC::add(t); !d.is_zero()) out.emplace_back(k, std::move(d));
    return out;
  }

  // Partials by the symbols of wrt that e contains; derivative() of each part with the same terms in the same order.
  Partials of(const GiNaC::ex& e) {
    switch (kind_of(e)) {
      case Kind::Numeric:
      case Kind::Constant: return {};
      case Kind::Symbol: {  // found by name, matched by serial as diff() does (a realsymbol compares unequal to s)
        Partials p;
        const auto [first, last] = index.equal_range(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
        for (auto it = first; it != last; ++it)
          if (GiNaC::ex d = derivative(e, wrt[it->second]); !d.is_zero()) p.emplace_back(it->second, std::move(d));
        std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        return p;
      }
      case Kind::Add: {
        std::vector<Partials> parts;
        for (const GiNaC::ex& t : e)
          if (Partials p = of(t); !p.empty()) parts.push_back(std::move(p));
        if (parts.size() == 1) return std::move(parts[0]);
        return sum(std::move(parts));
      }
      case Kind::Mul: {  // product rule: factor i replaced by its partial, per index
        const GiNaC::exvector factors(e.begin(), e.end());
        std::vector<Partials> parts;
        for (size_t i = 0; i < factors.size(); ++i) {
          Partials p = of(factors[i]);
          for (auto& [k, d] : p) {
            GiNaC::exvector term = factors;
            term[i] = std::move(d);
            d = GiNaC::mul(term);
          }
          if (!p.empty()) parts.push_back(std::move(p));
        }
        if (parts.size() == 1) return std::move(parts[0]);
        return sum(std::move(parts));
      }
      case Kind::Power:
        if (GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
          Partials p = of(e.op(0));
          if (p.empty()) return {};
          const GiNaC::ex outer = e.op(1) * GiNaC::pow(e.op(0), e.op(1) - 1);
          for (auto& [k, d] : p) d = outer * d;
          return p;
        }
        break;
      case Kind::Function:
        if (e.nops() == 1 && (is_ex_the_function(e, GiNaC::sin) || is_ex_the_function(e, GiNaC::cos))) {
          Partials p = of(e.op(0));
          if (p.empty()) return {};
          const GiNaC::ex outer = is_ex_the_function(e, GiNaC::sin) ? GiNaC::cos(e.op(0)) : -GiNaC::sin(e.op(0));
          for (auto& [k, d] : p) d = outer * d;
          return p;
        }
        break;
      case Kind::Other: break;
    }
    // Anything else (tanh, atan, a symbolic exponent): derivative() by each symbol of wrt that e contains, found by
    // name as above. Not e.has(wrt[k]): has() compares by class too, and the callers' wrt are symbols sliced from
    // the realsymbols of the expressions, which has() never finds (tanh's partials were lost that way).
    std::set<size_t> in_e;
    for (const std::string& name : symbol_names(e)) {
      const auto [first, last] = index.equal_range(name);
      for (auto i = first; i != last; ++i) in_e.insert(i->second);
    }
    Partials p;
    for (size_t k : in_e)
      if (GiNaC::ex d = derivative(e, wrt[k]); !d.is_zero()) p.emplace_back(k, std::move(d));
    return p;
  }
};

}  // namespace

std::vector<GiNaC::ex> gradient(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& wrt) {
  GradientWalk walk{wrt, {}};
  for (size_t k = 0; k < wrt.size(); ++k) walk.index.emplace(wrt[k].get_name(), k);
  std::vector<GiNaC::ex> g(wrt.size(), GiNaC::ex(0));
  for (auto& [k, d] : walk.of(e)) g[k] = std::move(d);
  return g;
}

}  // namespace omnigen
