// Units of measure: one table for specs (generator/spec) and log mappings (runtime/omnigen/fit_log_io.hpp).
//
// A unit is a product of factors separated by spaces or '*', each a named unit with an optional SI prefix and an
// integer exponent ('^2', '^-1'); a '/' puts every factor after it in the denominator: "kg m^2", "g cm^2",
// "N m s", "Nm", "mN m", "N m/A", "V s/rad", "m/s^2", "rad/s", "Ohm", "ms", "ns". The scale to SI is kept exactly
// (a rational times a power of ten times a power of pi) so that the generator converts spec values without
// rounding; the dimension is the exponents of m, kg, s, A and rad. SI counts rad as dimensionless: the spec's
// checks compare dimensions without it (N m/A equals V s/rad), the log mappings with it (an angle is not a duty).
#pragma once

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

namespace omnigen::units {

// Exponents of the base units m, kg, s, A, rad.
struct Dimension {
  std::array<int, 5> e{};
  bool operator==(const Dimension& o) const { return e == o.e; }
  bool operator!=(const Dimension& o) const { return e != o.e; }
  // Equal as SI dimensions, rad being dimensionless.
  bool same_si(const Dimension& o) const {
    for (int i = 0; i < 4; ++i)
      if (e[i] != o.e[i]) return false;
    return true;
  }
};

// num/den * 10^pow10 * pi^pow_pi.
struct Scale {
  std::int64_t num = 1, den = 1;
  int pow10 = 0, pow_pi = 0;
  double value() const { return double(num) / double(den) * std::pow(10.0, pow10) * std::pow(M_PI, pow_pi); }
  bool is_one() const { return num == den && pow10 == 0 && pow_pi == 0; }
};

struct Unit {
  Scale scale;
  Dimension dim;
  double factor() const { return scale.value(); }  // SI value = factor * value in this unit
};

namespace detail {

struct Named {
  const char* name;
  Scale scale;
  Dimension dim;
  bool prefixable;
};

// m kg s A rad
inline const std::vector<Named>& named() {
  static const std::vector<Named> t = {
      {"m", {}, {{1, 0, 0, 0, 0}}, true},
      {"g", {1, 1, -3, 0}, {{0, 1, 0, 0, 0}}, true},
      {"s", {}, {{0, 0, 1, 0, 0}}, true},
      {"min", {60, 1, 0, 0}, {{0, 0, 1, 0, 0}}, false},
      {"h", {3600, 1, 0, 0}, {{0, 0, 1, 0, 0}}, false},
      {"A", {}, {{0, 0, 0, 1, 0}}, true},
      {"rad", {}, {{0, 0, 0, 0, 1}}, true},
      {"deg", {1, 180, 0, 1}, {{0, 0, 0, 0, 1}}, false},
      {"rev", {2, 1, 0, 1}, {{0, 0, 0, 0, 1}}, false},
      {"rpm", {2, 60, 0, 1}, {{0, 0, -1, 0, 1}}, false},
      {"Hz", {}, {{0, 0, -1, 0, 0}}, true},
      {"N", {}, {{1, 1, -2, 0, 0}}, true},
      {"Nm", {}, {{2, 1, -2, 0, 0}}, true},
      {"J", {}, {{2, 1, -2, 0, 0}}, true},
      {"W", {}, {{2, 1, -3, 0, 0}}, true},
      {"V", {}, {{2, 1, -3, -1, 0}}, true},
      {"Ohm", {}, {{2, 1, -3, -2, 0}}, true},
      {"ohm", {}, {{2, 1, -3, -2, 0}}, true},
      {"1", {}, {}, false},
      {"%", {1, 1, -2, 0}, {}, false},
  };
  return t;
}

inline bool mul_checked(std::int64_t& a, std::int64_t b) { return !__builtin_mul_overflow(a, b, &a); }

// scale *= s^k; false on overflow.
inline bool accumulate(Scale& acc, const Scale& s, int k) {
  const int n = k < 0 ? -k : k;
  for (int i = 0; i < n; ++i) {
    if (!mul_checked(k > 0 ? acc.num : acc.den, s.num) || !mul_checked(k > 0 ? acc.den : acc.num, s.den)) return false;
    const std::int64_t g = std::gcd(acc.num, acc.den);
    acc.num /= g;
    acc.den /= g;
  }
  acc.pow10 += k * s.pow10;
  acc.pow_pi += k * s.pow_pi;
  return true;
}

inline std::optional<Unit> factor_unit(const std::string& name) {
  for (const auto& u : named())
    if (name == u.name) return Unit{u.scale, u.dim};
  static const std::array<std::pair<char, int>, 6> prefixes = {{{'n', -9}, {'u', -6}, {'m', -3}, {'c', -2}, {'k', 3}, {'M', 6}}};
  if (name.size() < 2) return std::nullopt;
  for (const auto& [p, e] : prefixes) {
    if (name[0] != p) continue;
    for (const auto& u : named())
      if (u.prefixable && name.compare(1, std::string::npos, u.name) == 0) {
        if (p == 'c' && std::string(u.name) != "m" && std::string(u.name) != "g") return std::nullopt;  // cm, cg only
        Scale s = u.scale;
        s.pow10 += e;
        return Unit{s, u.dim};
      }
  }
  return std::nullopt;
}

}  // namespace detail

// Parses a unit; nullopt (with the reason in *why) if it is not one. The empty text is not a unit.
inline std::optional<Unit> parse(const std::string& text, std::string* why = nullptr) {
  auto fail = [&](const std::string& reason) -> std::optional<Unit> {
    if (why) *why = reason;
    return std::nullopt;
  };
  if (text.size() > 64) return fail("longer than 64 characters");
  Unit u;
  bool denominator = false, any = false;
  size_t i = 0;
  while (i < text.size()) {
    const char ch = text[i];
    if (ch == ' ' || ch == '*') {
      ++i;
      continue;
    }
    if (ch == '/') {
      if (!any) return fail("'/' without a unit before it");
      denominator = true;
      ++i;
      continue;
    }
    size_t j = i;
    while (j < text.size() && text[j] != ' ' && text[j] != '*' && text[j] != '/' && text[j] != '^') ++j;
    const std::string name = text.substr(i, j - i);
    int power = 1;
    if (j < text.size() && text[j] == '^') {
      size_t k = j + 1;
      const bool neg = k < text.size() && text[k] == '-';
      if (neg) ++k;
      if (k >= text.size() || text[k] < '1' || text[k] > '4' || (k + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[k + 1]))))
        return fail("an exponent must be an integer from -4 to 4, after '" + name + "^'");
      power = (text[k] - '0') * (neg ? -1 : 1);
      j = k + 1;
    }
    const auto f = detail::factor_unit(name);
    if (!f) return fail("'" + name + "' is not a unit this table knows");
    if (denominator) power = -power;
    if (!detail::accumulate(u.scale, f->scale, power)) return fail("too many factors");
    for (int d = 0; d < 5; ++d) u.dim.e[d] += power * f->dim.e[d];
    any = true;
    i = j;
  }
  if (!any) return fail("no unit given");
  return u;
}

// The SI spelling of a dimension: "kg m^2 s^-2" (rad shown where the dimension has it); "1" if dimensionless.
inline std::string si_name(const Dimension& d) {
  static const char* base[5] = {"m", "kg", "s", "A", "rad"};
  std::string s;
  for (int idx : {1, 0, 2, 3, 4}) {
    const int k = d.e[idx];
    if (k == 0) continue;
    if (!s.empty()) s += ' ';
    s += base[idx];
    if (k != 1) {
      s += '^';
      s += std::to_string(k);  // not "^" + to_string(k): GCC 12 reports a false -Wrestrict there
    }
  }
  return s.empty() ? "1" : s;
}

// The dimensions the specs and mappings name, with a word for messages.
namespace dims {
inline constexpr Dimension none{};
inline constexpr Dimension length{{1, 0, 0, 0, 0}};
inline constexpr Dimension mass{{0, 1, 0, 0, 0}};
inline constexpr Dimension time{{0, 0, 1, 0, 0}};
inline constexpr Dimension current{{0, 0, 0, 1, 0}};
inline constexpr Dimension angle{{0, 0, 0, 0, 1}};
inline constexpr Dimension inertia{{2, 1, 0, 0, 0}};
inline constexpr Dimension torque{{2, 1, -2, 0, 0}};
inline constexpr Dimension force{{1, 1, -2, 0, 0}};
inline constexpr Dimension viscous{{2, 1, -1, 0, 0}};         // N m s (per rad)
inline constexpr Dimension speed{{1, 0, -1, 0, 0}};
inline constexpr Dimension angular_rate{{0, 0, -1, 0, 1}};
inline constexpr Dimension acceleration{{1, 0, -2, 0, 0}};
inline constexpr Dimension voltage{{2, 1, -3, -1, 0}};
inline constexpr Dimension resistance{{2, 1, -3, -2, 0}};
inline constexpr Dimension motor_constant{{2, 1, -2, -1, 0}};  // N m/A = V s/rad
}  // namespace dims

inline std::string describe(const Dimension& d) {
  static const std::vector<std::pair<Dimension, const char*>> words = {
      {dims::none, "a dimensionless number"}, {dims::length, "a length"}, {dims::mass, "a mass"},
      {dims::time, "a time"}, {dims::current, "a current"}, {dims::angle, "an angle"},
      {dims::inertia, "an inertia"}, {dims::torque, "a torque"}, {dims::force, "a force"},
      {dims::viscous, "a viscous coefficient"}, {dims::speed, "a speed"}, {dims::angular_rate, "an angular rate"},
      {dims::acceleration, "an acceleration"}, {dims::voltage, "a voltage"}, {dims::resistance, "a resistance"},
      {dims::motor_constant, "a motor constant"}};
  for (const auto& [dim, w] : words)
    if (dim == d) return w;
  for (const auto& [dim, w] : words)
    if (dim.same_si(d) && d.e[4] != 0) return std::string(w) + " per rad";
  return "a quantity in " + si_name(d);
}

}  // namespace omnigen::units
