#include "emit/expr_dag.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "symbolic/kind.hpp"

namespace omnigen::emit {

namespace {

std::uint64_t fnv(const std::string& s, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h;
}

std::string numeric_text(const GiNaC::numeric& v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

bool Dag::same(const Node& a, const Node& b) const {
  if (a.op != b.op || a.name != b.name || a.children != b.children) return false;
  if (a.op == Op::Number || a.op == Op::Pow) return a.value.is_equal(b.value);
  return true;
}

std::uint64_t Dag::number_hash(const GiNaC::numeric& v) {
  const bool small = v.is_rational() && abs(v.numer()) < GiNaC::numeric(1L << 40) && v.denom() < GiNaC::numeric(1L << 40);
  if (!small) return fnv(numeric_text(v));
  const std::pair<long, long> key{v.numer().to_long(), v.denom().to_long()};
  auto it = number_hash_.find(key);
  if (it == number_hash_.end()) it = number_hash_.emplace(key, fnv(numeric_text(v))).first;
  return it->second;
}

int Dag::intern(Node n) {
  std::uint64_t h = mix(fnv(n.name), static_cast<std::uint64_t>(n.op));
  if (n.op == Op::Number || n.op == Op::Pow) h = mix(h, number_hash(n.value));
  for (int c : n.children) h = mix(h, nodes_[static_cast<size_t>(c)].hash);
  n.hash = h;
  auto range = by_hash_.equal_range(h);
  for (auto it = range.first; it != range.second; ++it)
    if (same(nodes_[static_cast<size_t>(it->second)], n)) return it->second;
  nodes_.push_back(std::move(n));
  const int id = static_cast<int>(nodes_.size() - 1);
  by_hash_.emplace(h, id);
  return id;
}

int Dag::number(const GiNaC::numeric& v) {
  Node n{Op::Number, "", v, {}, 0};
  return intern(std::move(n));
}

int Dag::symbol(const std::string& name) { return intern(Node{Op::Symbol, name, 0, {}, 0}); }

// Operands are sorted by structural hash (ties are identical subtrees), so the order is independent of GiNaC's.
static void canonical_sort(std::vector<int>& ids, const Dag& dag) {
  std::sort(ids.begin(), ids.end(), [&](int a, int b) {
    const Node &na = dag.node(a), &nb = dag.node(b);
    if (na.hash != nb.hash) return na.hash < nb.hash;
    return a < b;
  });
}

// GiNaC merges equal bases and like terms itself, but "equal" is up to its own sign choice for integer powers of
// sums: when it writes Q^-1 as -(-Q)^-1, Q^-1 and Q^(-3/2) stay apart, and so do the terms they were to combine
// with. sum_power gives both the same base again; merging here makes the result independent of GiNaC's choice.
// The hash intern() would give a product of `factors` (in this order).
std::uint64_t Dag::product_hash(const std::vector<int>& factors) const {
  std::uint64_t h = mix(fnv(""), static_cast<std::uint64_t>(Op::Mul));
  for (int c : factors) h = mix(h, nodes_[static_cast<size_t>(c)].hash);
  return h;
}

// True when no two terms have the same rest (the term without its numeric coefficient), at most one is a plain
// nonzero number and no term is a number times a product of its own (a named local): then the sum below merges
// nothing and its terms are the given ones. This is the common case (GiNaC
// has combined like terms already), and it skips interning a product for each term's rest.
bool Dag::terms_distinct(const std::vector<int>& terms) const {
  std::vector<std::uint64_t> rests;
  rests.reserve(terms.size());
  int numbers = 0;
  for (int t : terms) {
    const Node& n = node(t);
    if (n.op == Op::Number) {
      if (n.value.is_zero() || ++numbers > 1) return false;
      continue;
    }
    std::uint64_t rest = n.hash;
    if (n.op == Op::Mul) {
      std::vector<int> others;
      for (int f : n.children)
        if (node(f).op != Op::Number) others.push_back(f);
      if (others.size() == 1 && node(others[0]).op == Op::Mul) return false;  // k * (a named product): merged below
      if (others.size() != n.children.size()) rest = others.size() == 1 ? node(others[0]).hash : product_hash(others);
    }
    rests.push_back(rest);
  }
  std::sort(rests.begin(), rests.end());
  return std::adjacent_find(rests.begin(), rests.end()) == rests.end();
}

int Dag::add(std::vector<int> terms) {
  if (terms_distinct(terms)) {
    if (terms.empty()) return number(0);
    if (terms.size() == 1) return terms[0];
    canonical_sort(terms, *this);
    return intern(Node{Op::Add, "", 0, std::move(terms), 0});
  }
  std::map<int, GiNaC::numeric> coeff;  // rest of a term (-1: none, a plain number) -> its coefficient
  std::vector<int> order;
  for (int t : terms) {
    GiNaC::numeric k = 1;
    int rest = t;
    const Node& n = node(t);
    if (n.op == Op::Number) {
      k = n.value;
      rest = -1;
    } else if (n.op == Op::Mul) {
      std::vector<int> others;
      for (int f : n.children)
        if (node(f).op == Op::Number) k *= node(f).value;
        else others.push_back(f);
      if (!k.is_equal(1)) rest = others.size() == 1 ? others[0] : intern(Node{Op::Mul, "", 0, others, 0});
    }
    auto it = coeff.find(rest);
    if (it == coeff.end()) {
      coeff.emplace(rest, k);
      order.push_back(rest);
    } else {
      it->second += k;
    }
  }
  std::vector<int> merged;
  for (int rest : order) {
    const GiNaC::numeric k = coeff[rest];
    if (k.is_zero()) continue;
    if (rest < 0) merged.push_back(number(k));
    else if (k.is_equal(1)) merged.push_back(rest);
    else if (node(rest).op == Op::Mul) {
      std::vector<int> f = node(rest).children;
      f.push_back(number(k));
      canonical_sort(f, *this);
      merged.push_back(intern(Node{Op::Mul, "", 0, std::move(f), 0}));
    } else {
      std::vector<int> f = {rest, number(k)};
      canonical_sort(f, *this);
      merged.push_back(intern(Node{Op::Mul, "", 0, std::move(f), 0}));
    }
  }
  if (merged.empty()) return number(0);
  if (merged.size() == 1) return merged[0];
  canonical_sort(merged, *this);
  return intern(Node{Op::Add, "", 0, std::move(merged), 0});
}

// True when the product below merges nothing: distinct bases, none a number, and at most one plain number other
// than 0 and 1. Then its factors are the given ones.
bool Dag::factors_distinct(const std::vector<int>& factors) const {
  std::vector<int> bases;
  bases.reserve(factors.size());
  int numbers = 0;
  for (int f : factors) {
    const Node& n = node(f);
    if (n.op == Op::Number) {
      if (n.value.is_zero() || n.value.is_equal(1) || ++numbers > 1) return false;
      continue;
    }
    const int base = n.op == Op::Pow ? n.children[0] : f;
    if (node(base).op == Op::Number) return false;
    bases.push_back(base);
  }
  std::sort(bases.begin(), bases.end());
  return std::adjacent_find(bases.begin(), bases.end()) == bases.end();
}

int Dag::mul(std::vector<int> factors) {
  if (factors_distinct(factors)) {
    if (factors.empty()) return number(1);
    if (factors.size() == 1) return factors[0];
    canonical_sort(factors, *this);
    return intern(Node{Op::Mul, "", 0, std::move(factors), 0});
  }
  GiNaC::numeric k = 1;
  std::map<int, GiNaC::numeric> exponent;  // base -> summed exponent
  std::vector<int> order;
  for (int f : factors) {
    const Node& n = node(f);
    if (n.op == Op::Number) {
      k *= n.value;
      continue;
    }
    const int base = n.op == Op::Pow ? n.children[0] : f;
    const GiNaC::numeric e = n.op == Op::Pow ? n.value : GiNaC::numeric(1);
    auto it = exponent.find(base);
    if (it == exponent.end()) {
      exponent.emplace(base, e);
      order.push_back(base);
    } else {
      it->second += e;
    }
  }
  std::vector<int> merged;
  for (int base : order) {
    const GiNaC::numeric e = exponent[base];
    if (e.is_zero()) continue;
    if (node(base).op == Op::Number && e.is_integer()) {
      k *= GiNaC::pow(node(base).value, e);
      continue;
    }
    merged.push_back(power(base, e));
  }
  if (k.is_zero()) return number(0);
  if (!k.is_equal(1) || merged.empty()) merged.push_back(number(k));
  if (merged.size() == 1) return merged[0];
  canonical_sort(merged, *this);
  return intern(Node{Op::Mul, "", 0, std::move(merged), 0});
}

int Dag::power(int base, const GiNaC::numeric& exponent) {
  if (exponent.is_equal(1)) return base;
  return intern(Node{Op::Pow, "", exponent, {base}, 0});
}

int Dag::function(const std::string& name, int arg) { return intern(Node{Op::Function, name, 0, {arg}, 0}); }

bool Dag::is_sum_power(const GiNaC::ex& e) {
  return kind_of(e) == Kind::Power && kind_of(e.op(0)) == Kind::Add && kind_of(e.op(1)) == Kind::Numeric &&
         GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer();
}

// GiNaC makes (a - b)^n "unit normal" by the sign of the sum's first term in its own, run-dependent order: (R - h)^-3
// in one run is -(h - R)^-3 in the next. Here the choice between the sum and its negation is ours: fewer negative
// terms, then the smaller structural hash. flip says that the power then carries a factor -1.
int Dag::sum_power(const GiNaC::ex& e, bool& flip) {
  const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
  auto negatives = [&](int sum) {
    int k = 0;
    for (int t : node(sum).children) {
      const Node& c = node(t);
      if (c.op == Op::Number && c.value.is_negative()) ++k;
      if (c.op == Op::Mul)
        for (int f : c.children)
          if (node(f).op == Op::Number && node(f).value.is_negative()) ++k;
    }
    return k;
  };
  const int base = from_ex(e.op(0)), neg = from_ex(GiNaC::expand(-e.op(0)));
  const int kb = negatives(base), kn = negatives(neg);
  const bool use_neg = kn < kb || (kn == kb && node(neg).hash < node(base).hash);
  flip = use_neg && n.is_odd();
  return power(use_neg ? neg : base, n);
}

int Dag::from_ex(const GiNaC::ex& e) {
  auto it = memo_.find(e);
  if (it != memo_.end()) return it->second;
  int id;
  switch (kind_of(e)) {
    case Kind::Numeric: {
      const GiNaC::numeric& v = GiNaC::ex_to<GiNaC::numeric>(e);
      if (!v.is_real()) throw std::invalid_argument("complex number in an expression to emit");
      id = number(v);
      break;
    }
    case Kind::Symbol: {
      const std::string name = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
      auto a = aliases_.find(name);
      id = a != aliases_.end() ? a->second : symbol(name);
      break;
    }
    case Kind::Constant:
      // Pi and friends are printed as their value; keep them exact until printing.
      id = number(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)));
      break;
    case Kind::Add: {
      std::vector<int> terms;
      terms.reserve(e.nops());
      for (const GiNaC::ex& t : e) terms.push_back(from_ex(t));
      id = add(std::move(terms));
      break;
    }
    case Kind::Mul: {
      std::vector<int> factors;
      bool negate = false;
      GiNaC::numeric coeff = 1;  // the coefficient, with the signs of the powers
      for (const GiNaC::ex& f : e) {  // op(i) of a product builds each power anew: once each
        if (kind_of(f) == Kind::Numeric) {
          coeff = coeff.mul(GiNaC::ex_to<GiNaC::numeric>(f));
          continue;
        }
        bool flip = false;
        factors.push_back(is_sum_power(f) ? sum_power(f, flip) : from_ex(f));
        negate = negate != flip;
      }
      if (negate) coeff = -coeff;
      if (!coeff.is_equal(1)) factors.push_back(number(coeff));
      id = mul(std::move(factors));
      break;
    }
    case Kind::Power: {
      if (is_sum_power(e)) {
        bool flip = false;
        id = sum_power(e, flip);
        if (flip) id = mul({id, number(-1)});
        break;
      }
      const GiNaC::ex ex_exp = e.op(1);
      if (!GiNaC::is_a<GiNaC::numeric>(ex_exp)) throw std::invalid_argument("symbolic exponent in an expression to emit");
      id = power(from_ex(e.op(0)), GiNaC::ex_to<GiNaC::numeric>(ex_exp));
      break;
    }
    case Kind::Function: {
      const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
      static const char* supported[] = {"sin", "cos", "tan", "exp", "log", "tanh", "atan", "abs"};
      if (std::find(std::begin(supported), std::end(supported), name) == std::end(supported))
        throw std::invalid_argument("function " + name + " cannot be emitted");
      id = function(name, from_ex(e.op(0)));
      break;
    }
    default: {
      std::ostringstream s;
      s << e;
      throw std::invalid_argument("cannot emit expression " + s.str());
    }
  }
  memo_.emplace(e, id);
  return id;
}

}  // namespace omnigen::emit
