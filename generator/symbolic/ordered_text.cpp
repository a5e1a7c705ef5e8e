#include "symbolic/ordered_text.hpp"

#include <algorithm>
#include <sstream>
#include <utility>
#include <vector>

namespace omnigen {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

std::string ginac_text(const ex& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}

bool is_number(const ex& e) { return is_a<numeric>(e); }

// Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "(" + t + ")" here.
std::string in_parens(const std::string& t) {
  std::string s;
  s.reserve(t.size() + 2);
  s += '(';
  s += t;
  s += ')';
  return s;
}
bool negative(const std::string& t) { return !t.empty() && t[0] == '-'; }
std::string without_sign(const std::string& t) { return negative(t) ? t.substr(1) : t; }
std::string negated(const std::string& t) { return negative(t) ? t.substr(1) : "-" + t; }

// Terms in a fixed order: by their text without the sign, then the sign.
void sort_terms(std::vector<std::string>& terms) {
  std::sort(terms.begin(), terms.end(), [](const std::string& a, const std::string& b) {
    const std::string ka = without_sign(a), kb = without_sign(b);
    return ka != kb ? ka < kb : a < b;
  });
}

std::string joined_terms(const std::vector<std::string>& terms) {
  std::string s;
  for (const auto& t : terms) s += (s.empty() || negative(t)) ? t : "+" + t;
  return s;
}

// A sum as its constant (empty if none) and its other terms, sorted.
struct Terms {
  std::string constant;
  std::vector<std::string> rest;
  std::string text() const {
    std::vector<std::string> all = rest;
    if (!constant.empty()) all.insert(all.begin(), constant);  // GiNaC writes the constant first: -3+x
    return joined_terms(all);
  }
};

Terms sum_terms(const ex& e) {
  Terms t;
  for (size_t i = 0; i < e.nops(); ++i) {
    if (is_number(e.op(i))) t.constant = ordered_text(e.op(i));
    else t.rest.push_back(ordered_text(e.op(i)));
  }
  sort_terms(t.rest);
  return t;
}

// A sum with the first of its sorted terms positive, and whether it had to be negated for that. GiNaC writes
// (r-a)^(-1) in one run and -(a-r)^(-1) in another, (a-b)*c or -(b-a)*c, depending on its internal order; as a
// factor or the base of an integer power, a sum is written in this form, the sign moved in front.
std::pair<bool, std::string> sum_with_positive_lead(const ex& e) {
  Terms t = sum_terms(e);
  if (t.rest.empty() || !negative(t.rest.front())) return {false, t.text()};
  for (auto& term : t.rest) term = negated(term);
  if (!t.constant.empty()) t.constant = negated(t.constant);
  sort_terms(t.rest);
  return {true, t.text()};
}

std::string product_text(const ex& e) {
  std::vector<std::string> factors;
  numeric coefficient = 1;
  for (size_t i = 0; i < e.nops(); ++i) {
    const ex& f = e.op(i);
    if (is_number(f)) {
      coefficient *= ex_to<numeric>(f);
      continue;
    }
    if (is_a<GiNaC::add>(f)) {
      const auto [flipped, t] = sum_with_positive_lead(f);
      if (flipped) coefficient = -coefficient;
      factors.push_back(in_parens(t));
      continue;
    }
    std::string t = ordered_text(f);
    if (negative(t)) coefficient = -coefficient, t = t.substr(1);  // a power of a sum may carry a sign
    factors.push_back(t);
  }
  std::sort(factors.begin(), factors.end());
  std::string s;
  for (const auto& f : factors) s += (s.empty() ? "" : "*") + f;
  if (coefficient == 1) return s;
  if (coefficient == -1) return "-" + s;
  const std::string c = ginac_text(coefficient);
  return (coefficient.is_real() ? c : in_parens(c)) + "*" + s;
}

std::string power_text(const ex& e) {
  const ex& base = e.op(0);
  const ex& exponent = e.op(1);
  if (exponent == numeric(1, 2)) return "sqrt" + in_parens(ordered_text(base));
  const bool plain = is_a<GiNaC::symbol>(exponent) || (is_number(exponent) && ex_to<numeric>(exponent).is_pos_integer());
  const std::string x = plain ? ordered_text(exponent) : in_parens(ordered_text(exponent));
  if (is_a<GiNaC::add>(base) && is_number(exponent) && ex_to<numeric>(exponent).is_integer()) {
    const auto [flipped, t] = sum_with_positive_lead(base);
    std::string s = flipped && ex_to<numeric>(exponent).is_odd() ? "-" : "";
    s += in_parens(t);
    s += '^';
    s += x;
    return s;
  }
  bool paren = is_a<GiNaC::add>(base) || is_a<GiNaC::mul>(base) || is_a<GiNaC::power>(base);
  if (is_number(base)) {
    const numeric& n = ex_to<numeric>(base);
    paren = n.is_negative() || !n.is_integer() || !n.is_real();
  }
  const std::string b = ordered_text(base);
  return (paren ? in_parens(b) : b) + "^" + x;
}

}  // namespace

std::string ordered_text(const ex& e) {
  if (is_a<GiNaC::add>(e)) return sum_terms(e).text();
  if (is_a<GiNaC::mul>(e)) return product_text(e);
  if (is_a<GiNaC::power>(e)) return power_text(e);
  if (is_a<GiNaC::function>(e)) {
    std::string args;
    for (size_t i = 0; i < e.nops(); ++i) {
      if (i) args += ',';
      args += ordered_text(e.op(i));
    }
    return ex_to<GiNaC::function>(e).get_name() + in_parens(args);
  }
  return ginac_text(e);  // numbers, symbols, constants (Pi)
}

}  // namespace omnigen
