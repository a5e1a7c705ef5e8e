// Helpers for symbolic tests: equality is (a - b) == 0 after normal(), never a string comparison.
#pragma once

#include <ginac/ginac.h>


namespace omnigen::test {

inline bool sym_equal(const GiNaC::ex& a, const GiNaC::ex& b) {
  return GiNaC::normal(GiNaC::expand(a - b)).is_zero();
}

}  // namespace omnigen::test
