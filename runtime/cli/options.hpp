// omnisim's command-line helpers: numbers and name=value lists, each failing with UserError (exit 2).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "omnigen/user_error.hpp"

namespace omnisim {

using omnigen::UserError;

// What a command was given, by option name (a flag as "1"): omnigen::command_line::given().
using Options = std::map<std::string, std::string>;

inline double number(const std::string& s, const std::string& what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || s.empty() || !std::isfinite(v)) throw UserError(what + ": expected a finite number, got '" + s + "'");
  return v;
}

inline std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s.append(i ? ", " : "").append(v[i]);
  return s;
}

// "k=v,k=v" as (name, value) pairs in order.
inline std::vector<std::pair<std::string, double>> pairs(const std::string& list, const std::string& option) {
  std::vector<std::pair<std::string, double>> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw UserError(option + ": expected name=value, got '" + item + "'");
    out.emplace_back(item.substr(0, eq), number(item.substr(eq + 1), option + " " + item.substr(0, eq)));
  }
  return out;
}

// "k=v,k=v" into values[index of k in names]; unknown names are an error that lists the valid ones.
inline void assign(const std::string& list, const std::vector<std::string>& names, std::vector<double>& values,
                   const std::string& option) {
  for (const auto& [k, v] : pairs(list, option)) {
    const auto it = std::find(names.begin(), names.end(), k);
    if (it == names.end()) throw UserError(option + ": unknown name '" + k + "' (expected one of: " + join(names) + ")");
    values[static_cast<size_t>(it - names.begin())] = v;
  }
}

inline std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// --t-end and --dt, checked: the output times are 0, dt, ..., t_end, so t_end must be a whole number of steps.
inline void times(const Options& o, const std::string& command, double& t_end, double& dt) {
  if (!o.count("--t-end") || !o.count("--dt")) throw UserError(command + " expects --t-end T and --dt D");
  t_end = number(o.at("--t-end"), "--t-end"), dt = number(o.at("--dt"), "--dt");
  if (!(t_end > 0) || !(dt > 0) || dt > t_end) throw UserError("expected 0 < --dt <= --t-end");
  if (t_end / dt > 1e7) throw UserError("--t-end / --dt asks for more than 1e7 output rows");
  const double steps = t_end / dt;
  if (std::abs(steps - std::round(steps)) > 1e-9 * steps)
    throw UserError("--t-end " + o.at("--t-end") + " is not a whole number of --dt " + o.at("--dt") + " steps");
}

// 0, dt, ..., t_end with the last one exactly t_end (k t_end / n, not k dt, which can overshoot by rounding).
inline std::vector<double> output_times(double t_end, double dt) {
  const long n = std::lround(t_end / dt);
  std::vector<double> t(static_cast<size_t>(n) + 1);
  for (long k = 0; k <= n; ++k) t[static_cast<size_t>(k)] = t_end * static_cast<double>(k) / static_cast<double>(n);
  return t;
}

}  // namespace omnisim
