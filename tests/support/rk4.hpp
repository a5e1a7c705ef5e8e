// Fixed-step RK4 for tests that compare two formalisms or a closed form with raw-pointer right-hand sides: a thin
// adapter over the runtime's omnigen::rk4, so both sides of a comparison use the same method and step.
#pragma once

#include <vector>

#include "omnigen/integrate.hpp"

namespace omnigen::test {

// f(x, xdot) evaluates the derivative; integrates x over `steps` steps of size h, in place.
template <class F>
void rk4(F f, std::vector<double>& x, double h, long steps) {
  const Rhs g = [&](double, const Vec& s, Vec& d) {
    d.resize(s.size());
    f(s.data(), d.data());
  };
  const Vec out = omnigen::rk4(g, 0, Eigen::Map<const Vec>(x.data(), static_cast<Eigen::Index>(x.size())), h, steps);
  x.assign(out.data(), out.data() + out.size());
}

}  // namespace omnigen::test
