#include "emit/coefficients.hpp"

#include <algorithm>

#include "symbolic/symbols.hpp"

namespace omnigen::emit {

using GiNaC::ex;

CoefficientHoister::CoefficientHoister(std::set<std::string> constants, std::string stem)
    : constants_(std::move(constants)), stem_(std::move(stem)) {}

void CoefficientHoister::begin_routine() {
  locals_.clear();
  local_count_ = 0;
}

bool CoefficientHoister::is_constant(const ex& e) const {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it) && !constants_.count(GiNaC::ex_to<GiNaC::symbol>(*it).get_name())) return false;
  return true;
}

ex CoefficientHoister::named(const ex& value) {
  auto it = by_value_.find(value);
  if (it != by_value_.end()) return it->second;
  const std::string name = "c_" + stem_ + "_" + std::to_string(new_constants_.size());
  new_constants_.emplace_back(name, value);
  constants_.insert(name);
  return by_value_.emplace(value, sym(name)).first->second;
}

// Splits a term into its numeric factor and the rest.
static void split_number(const ex& t, GiNaC::numeric& k, ex& rest) {
  k = 1;
  rest = t;
  if (GiNaC::is_a<GiNaC::numeric>(t)) {
    k = GiNaC::ex_to<GiNaC::numeric>(t);
    rest = 1;
  } else if (GiNaC::is_a<GiNaC::mul>(t)) {
    GiNaC::exvector others;
    for (const ex& f : t) {
      if (GiNaC::is_a<GiNaC::numeric>(f)) k *= GiNaC::ex_to<GiNaC::numeric>(f);
      else others.push_back(f);
    }
    rest = GiNaC::mul(others);
  }
}

ex CoefficientHoister::coefficient(const ex& k) {
  if (GiNaC::is_a<GiNaC::numeric>(k) || GiNaC::is_a<GiNaC::symbol>(k)) return k;
  // k = k0 * prime, k0 the number of the term that comes first in the structural order: k, -k, 2k share `prime`
  // (d/dw of K w^2 is 2 K w, and its 2K is then 2 times the constant K, not a second sum of products).
  const GiNaC::exvector terms = GiNaC::is_a<GiNaC::add>(k) ? GiNaC::exvector(k.begin(), k.end()) : GiNaC::exvector{k};
  GiNaC::numeric k0 = 1;
  std::uint64_t first = 0;
  bool any = false;
  for (const ex& t : terms) {
    GiNaC::numeric n;
    ex rest;
    split_number(t, n, rest);
    if (GiNaC::is_a<GiNaC::numeric>(rest)) continue;  // the constant term of a sum
    const std::uint64_t h = hash(rest);
    if (!any || h < first) first = h, k0 = n, any = true;
  }
  if (!any) return k;  // cannot happen for an expanded non-number; keep it as it is
  const ex prime = GiNaC::expand(k / k0);
  const ex p = GiNaC::is_a<GiNaC::symbol>(prime) ? prime : named(prime);
  if (k0.is_equal(1)) return p;
  if (k0.is_equal(-1)) return -p;
  return named(k0 * p);
}

ex CoefficientHoister::state_part(const ex& m, std::vector<std::pair<std::string, ex>>& locals) {
  // Only a product or a sum needs a name: GiNaC would merge a product's factors into the coefficient's product,
  // and the printer expands K (a + b); a power or a function stays one node of the Dag, shared by the
  // common-subexpression pass.
  if (!GiNaC::is_a<GiNaC::mul>(m) && !GiNaC::is_a<GiNaC::add>(m)) return m;
  auto it = locals_.find(m);
  if (it != locals_.end()) return it->second;
  // sp = state part; a local of this routine only, so a spec's own name "sp0" (a parameter, read as p_sp0 where it
  // is read at all) never meets it.
  const std::string name = "sp" + std::to_string(local_count_++);
  locals.emplace_back(name, m);
  return locals_.emplace(m, sym(name)).first->second;
}

ex CoefficientHoister::collect(const ex& e, std::vector<std::pair<std::string, ex>>& locals) {
  const ex x = GiNaC::expand(e);
  if (GiNaC::is_a<GiNaC::numeric>(x)) return x;
  struct Group {
    ex part;
    GiNaC::exvector coefficient;
    std::uint64_t hash;
  };
  std::vector<Group> groups;
  std::map<ex, size_t, GiNaC::ex_is_less> index;  // state part -> its group; looked up only
  const GiNaC::exvector terms = GiNaC::is_a<GiNaC::add>(x) ? GiNaC::exvector(x.begin(), x.end()) : GiNaC::exvector{x};
  for (const ex& t : terms) {
    GiNaC::exvector k, part;
    if (GiNaC::is_a<GiNaC::mul>(t)) {
      for (const ex& f : t) (GiNaC::is_a<GiNaC::numeric>(f) || is_constant(f) ? k : part).push_back(f);
    } else {
      (GiNaC::is_a<GiNaC::numeric>(t) || is_constant(t) ? k : part).push_back(t);
    }
    const ex p = GiNaC::mul(part);
    auto it = index.find(p);
    if (it == index.end()) {
      it = index.emplace(p, groups.size()).first;
      groups.push_back({p, {}, 0});
    }
    groups[it->second].coefficient.push_back(GiNaC::mul(k));
  }
  // New constants and locals are named in this order, which must not depend on GiNaC's term order.
  for (Group& g : groups) g.hash = hash(g.part);
  std::stable_sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) { return a.hash < b.hash; });
  // Terms with the same constant (up to sign) share one multiply: K a - K b = K (a - b), a named sum (the
  // drive torques of wheels whose columns of S^-1 G are equal: K (tau_1 + tau_2)).
  struct Factor {
    ex constant;
    std::vector<std::pair<int, ex>> parts;  // (sign, state part)
  };
  std::vector<Factor> factors;
  std::map<ex, size_t, GiNaC::ex_is_less> by_constant;  // looked up only
  GiNaC::exvector out;
  for (const Group& g : groups) {
    const ex k = GiNaC::expand(GiNaC::add(g.coefficient));
    if (k.is_zero()) continue;
    ex c = coefficient(k);
    int sign = 1;
    if (GiNaC::is_a<GiNaC::mul>(c) && c.nops() == 2 && c.op(1).is_equal(-1)) c = c.op(0), sign = -1;
    if (!GiNaC::is_a<GiNaC::symbol>(c)) {  // a number times the part: nothing to merge it with
      out.push_back(c * g.part);
      continue;
    }
    auto it = by_constant.find(c);
    if (it == by_constant.end()) {
      it = by_constant.emplace(c, factors.size()).first;
      factors.push_back({c, {}});
    }
    factors[it->second].parts.emplace_back(sign, g.part);
  }
  for (const Factor& f : factors) {
    // The first part with a + sign: K (a - b), -K (a + b), never K (-a - b).
    const int first = f.parts[0].first;
    GiNaC::exvector sum;
    for (const auto& [sign, part] : f.parts) sum.push_back(sign == first ? part : -part);
    out.push_back(first * f.constant * state_part(GiNaC::add(sum), locals));
  }
  return GiNaC::add(out);
}

}  // namespace omnigen::emit
