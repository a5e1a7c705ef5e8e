// Contact forces, normal loads and friction utilisation along a run (issue 17, docs/contact.md): evaluates the
// generated contact routines through AnyModel, and keeps the summary a user wants (the largest utilisation, where
// and when; the first slip and the first lift-off).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "omnigen/any_model.hpp"

namespace omnigen {

// Components of each wheel's ground force in contact_forces: (Fx, Fy) in the body frame on the plane; on a sphere
// the tangential force Lambda_i alpha_i, (Fx, Fy, Fz) in body axes (docs/contact.md).
inline size_t force_components(const AnyModel& m) { return m.surface == "sphere" ? 3 : 2; }

// One sample: per wheel the normal load N_i, the ground force F_i (force_components values per wheel) and u_i =
// |F_i| / (mu_i N_i) (NaN for a wheel without mu; +inf when N_i <= 0 and F_i != 0).
struct ContactSample {
  std::vector<double> N, F, util;
  size_t dim = 2;  // force components per wheel
  std::vector<double> force(size_t i) const { return std::vector<double>(F.begin() + static_cast<std::ptrdiff_t>(dim * i), F.begin() + static_cast<std::ptrdiff_t>(dim * (i + 1))); }
};

inline bool has_contact(const AnyModel& m) { return static_cast<bool>(m.contact_forces) && static_cast<bool>(m.normal_loads); }

// f = |F_i|.
inline double utilisation_of_magnitude(double f, double mu, double N) {
  if (!(mu > 0)) return std::numeric_limits<double>::quiet_NaN();
  if (N <= 0) return f > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  return f / (mu * N);
}

inline double utilisation(double Fx, double Fy, double mu, double N) { return utilisation_of_magnitude(std::hypot(Fx, Fy), mu, N); }

inline ContactSample contact_at(const AnyModel& m, const std::vector<double>& c, const double* x, const double* u) {
  const size_t n = static_cast<size_t>(m.nw), d = force_components(m);
  ContactSample s{std::vector<double>(n), std::vector<double>(d * n), std::vector<double>(n), d};
  std::vector<double> mu(n);
  m.contact_forces(x, u, c.data(), s.F.data());
  m.normal_loads(x, u, c.data(), s.N.data());
  m.friction_coefficients(c.data(), mu.data());
  for (size_t i = 0; i < n; ++i) {
    const double* f = s.F.data() + d * i;
    s.util[i] = utilisation_of_magnitude(d == 2 ? std::hypot(f[0], f[1]) : std::hypot(f[0], f[1], f[2]), mu[i], s.N[i]);
  }
  return s;
}

// CSV column names: N_<w>, Fx_<w>, Fy_<w> (and Fz_<w> on a sphere) for every wheel, util_<w> for the wheels with mu.
inline std::vector<std::string> contact_columns(const AnyModel& m) {
  std::vector<std::string> cols;
  for (const auto& w : m.wheel_names) {
    cols.insert(cols.end(), {"N_" + w, "Fx_" + w, "Fy_" + w});
    if (force_components(m) == 3) cols.push_back("Fz_" + w);
  }
  for (size_t i = 0; i < m.wheel_names.size(); ++i)
    if (m.mu_given[i]) cols.push_back("util_" + m.wheel_names[i]);
  return cols;
}

// The values in the order of contact_columns.
inline std::vector<double> contact_values(const AnyModel& m, const ContactSample& s) {
  std::vector<double> v;
  for (size_t i = 0; i < s.N.size(); ++i) {
    v.push_back(s.N[i]);
    for (size_t k = 0; k < s.dim; ++k) v.push_back(s.F[s.dim * i + k]);
  }
  for (size_t i = 0; i < s.N.size(); ++i)
    if (m.mu_given[i]) v.push_back(s.util[i]);
  return v;
}

// Along a run: the largest utilisation and where/when, the first time a wheel would slip (u > 1) or lift off (N <= 0).
struct ContactSummary {
  double max_util = -1, max_time = 0;
  int max_wheel = -1;
  double slip_time = std::numeric_limits<double>::quiet_NaN(), lift_time = std::numeric_limits<double>::quiet_NaN();
  int slip_wheel = -1, lift_wheel = -1;

  void add(double t, const ContactSample& s) {
    for (size_t i = 0; i < s.N.size(); ++i) {
      const int w = static_cast<int>(i);
      if (s.util[i] > max_util) max_util = s.util[i], max_time = t, max_wheel = w;
      if (slip_wheel < 0 && s.util[i] > 1 && s.N[i] > 0) slip_wheel = w, slip_time = t;
      if (lift_wheel < 0 && !(s.N[i] > 0)) lift_wheel = w, lift_time = t;
    }
  }
};

// One line for stderr, with the assumption behind the loads of more than three wheels.
inline std::string contact_summary_line(const AnyModel& m, const ContactSummary& s) {
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return std::string(b);
  };
  std::string line = "contact: ";
  if (s.max_wheel < 0) line += "no wheel has mu (no friction check)";
  else line += "largest utilisation " + num(s.max_util) + " at wheel " + m.wheel_names[static_cast<size_t>(s.max_wheel)] +
               ", t = " + num(s.max_time);
  line += s.slip_wheel < 0 ? "; no slip" : "; first slip: wheel " + m.wheel_names[static_cast<size_t>(s.slip_wheel)] +
                                             " at t = " + num(s.slip_time);
  line += s.lift_wheel < 0 ? "; no lift-off" : "; first lift-off: wheel " + m.wheel_names[static_cast<size_t>(s.lift_wheel)] +
                                                 " at t = " + num(s.lift_time);
  const bool sphere = m.surface == "sphere";
  if (m.nw > 3)
    line += " (loads of " + std::to_string(m.nw) + " wheels: " +
            (sphere ? "equal radial wheel stiffnesses" : "rigid platform on equal vertical wheel stiffnesses") + ")";
  if (!m.com_height_given && !sphere) line += " (no platform.com_height: platform mass taken at ground level)";
  return line;
}

}  // namespace omnigen
