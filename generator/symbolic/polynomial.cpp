#include "symbolic/polynomial.hpp"

#include <map>
#include <stdexcept>

namespace omnigen {

using GiNaC::ex;

namespace {

// Whether e contains one of the variables, in one walk (not one has() per variable: a constraint of the 64-wheel
// ring has 67 velocities).
bool has_variable(const ex& e, const std::map<ex, size_t, GiNaC::ex_is_less>& index) {
  if (index.count(e)) return true;
  for (size_t i = 0; i < e.nops(); ++i)
    if (has_variable(e.op(i), index)) return true;
  return false;
}

// Splits one term of an expanded sum into (coefficient, indices of the variables it contains, with repetition).
std::pair<ex, std::vector<size_t>> split_term(const ex& term, const std::map<ex, size_t, GiNaC::ex_is_less>& index) {
  std::vector<size_t> vars;
  GiNaC::exvector coeff;  // multiplied once at the end: a product built factor by factor is evaluated each time
  auto factor = [&](const ex& f) {
    auto it = index.find(f);
    if (it != index.end()) {
      vars.push_back(it->second);
      return;
    }
    if (GiNaC::is_a<GiNaC::power>(f)) {
      auto b = index.find(f.op(0));
      if (b != index.end()) {
        const ex e = f.op(1);
        if (!GiNaC::is_a<GiNaC::numeric>(e) || !GiNaC::ex_to<GiNaC::numeric>(e).is_pos_integer())
          throw std::invalid_argument("non-polynomial power of a velocity");
        for (int k = 0; k < GiNaC::ex_to<GiNaC::numeric>(e).to_int(); ++k) vars.push_back(b->second);
        return;
      }
    }
    if (has_variable(f, index)) throw std::invalid_argument("a velocity appears inside a non-polynomial factor");
    coeff.push_back(f);
  };
  if (GiNaC::is_a<GiNaC::mul>(term))
    for (size_t i = 0; i < term.nops(); ++i) factor(term.op(i));
  else
    factor(term);
  return {coeff.empty() ? ex(1) : coeff.size() == 1 ? coeff[0] : GiNaC::mul(coeff), vars};
}

// A sum of terms, added once (+= on a growing sum evaluates it again each time).
ex sum_of(const GiNaC::exvector& terms) {
  return terms.empty() ? ex(0) : terms.size() == 1 ? terms[0] : GiNaC::add(terms);
}

template <class F>
void for_each_term(const ex& e, F f) {
  const ex x = GiNaC::expand(e);
  if (GiNaC::is_a<GiNaC::add>(x))
    for (size_t i = 0; i < x.nops(); ++i) f(x.op(i));
  else if (!x.is_zero())
    f(x);
}

std::map<ex, size_t, GiNaC::ex_is_less> index_of(const std::vector<ex>& vars) {
  std::map<ex, size_t, GiNaC::ex_is_less> index;
  for (size_t i = 0; i < vars.size(); ++i) index.emplace(vars[i], i);
  return index;
}

}  // namespace

GiNaC::matrix quadratic_form(const ex& e, const std::vector<ex>& vars) {
  const auto index = index_of(vars);
  const unsigned n = static_cast<unsigned>(vars.size());
  std::vector<std::vector<GiNaC::exvector>> H(n, std::vector<GiNaC::exvector>(n));
  for_each_term(e, [&](const ex& t) {
    auto [c, v] = split_term(t, index);
    if (v.size() != 2) throw std::invalid_argument("not a quadratic form in the velocities");
    // c v_a v_b contributes c to H_ab and H_ba (a != b), 2c to H_aa.
    if (v[0] == v[1]) H[v[0]][v[0]].push_back(2 * c);
    else H[v[0]][v[1]].push_back(c), H[v[1]][v[0]].push_back(c);
  });
  GiNaC::matrix M(n, n);
  for (unsigned a = 0; a < n; ++a)
    for (unsigned b = 0; b < n; ++b) M(a, b) = sum_of(H[a][b]);
  return M;
}

std::vector<ex> linear_form(const ex& e, const std::vector<ex>& vars) {
  const auto index = index_of(vars);
  std::vector<GiNaC::exvector> terms(vars.size());
  for_each_term(e, [&](const ex& t) {
    auto [c, v] = split_term(t, index);
    if (v.size() != 1) throw std::invalid_argument("not a linear homogeneous form in the velocities");
    terms[v[0]].push_back(c);
  });
  std::vector<ex> g;
  for (const auto& t : terms) g.push_back(sum_of(t));
  return g;
}

}  // namespace omnigen
