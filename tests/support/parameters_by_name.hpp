// A generated header's parameter values looked up by name (its param_names), for test models written in terms of
// the spec's parameter names. An unknown name fails the test.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

using Param = std::function<double(const std::string&)>;

template <class Names>
Param params_of(const Names& names, const std::vector<double>& p) {
  return [&names, p](const std::string& n) -> double {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return p[i];
    FAIL("no parameter " << n);
    return NAN;
  };
}
