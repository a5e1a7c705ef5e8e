// A Newton-Euler test vehicle (sphere_newton_euler.hpp) written as a spec, so that a test can derive the same
// vehicle with omnigen and compare (platform inertia about its own centre of mass, numbers at 17 digits).
#pragma once

#include <cstdio>
#include <string>

#include "support/sphere_newton_euler.hpp"

namespace ne {

inline std::string spec_number(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

inline std::string spec_vector(const V3& v) {
  return std::string("[") + spec_number(v(0)) + ", " + spec_number(v(1)) + ", " + spec_number(v(2)) + "]";
}

inline std::string spec_text(const Vehicle& v) {
  const auto num = spec_number;
  const auto vec = spec_vector;
  std::string t = std::string("name: random_sphere\nsurface: {sphere: {radius: ") + num(v.R) + ", side: " + (v.inside ? "inside" : "outside") +
                  ", gravity: " + num(v.g) + "}}\nplatform: {mass: " + num(v.m0) + ", com: " + vec(v.c0) + ", inertia: [";
  for (int i = 0; i < 3; ++i) t += std::string(i ? ", " : "") + "[" + num(v.Ic(i, 0)) + ", " + num(v.Ic(i, 1)) + ", " + num(v.Ic(i, 2)) + "]";
  t += "]}\nwheels:\n";
  for (size_t i = 0; i < v.wheels.size(); ++i) {
    const auto& w = v.wheels[i];
    t += std::string("  - {name: w") + std::to_string(i + 1) + ", position: " + vec(w.r) + ", axle: " + vec(w.n) + ", roller_axis: " + vec(w.alpha) +
         ", radius: " + num(w.h) + ", mass: " + num(w.m) + ", inertia_axial: " + num(w.J) + ", inertia_diametral: " + num(w.Jt) + "}\n";
  }
  return t;
}

}  // namespace ne
