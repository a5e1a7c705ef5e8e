// Helpers for symbolic tests: equality is (a - b) == 0 after normal(), never a string comparison.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace omnigen::test {

inline bool sym_equal(const GiNaC::ex& a, const GiNaC::ex& b) {
  return GiNaC::normal(GiNaC::expand(a - b)).is_zero();
}

inline std::string str(const GiNaC::ex& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}

}  // namespace omnigen::test
