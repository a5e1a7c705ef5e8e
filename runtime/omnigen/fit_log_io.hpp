// Reading logs for identification: a CSV with a header of names (omnigen/csv.hpp), optionally through a YAML
// mapping file that renames columns and converts units into DESIGN names and SI units:
//
//     time: {column: t_ms, unit: ms}          # default: column t, seconds
//     columns:                                # DESIGN name: {column, unit, scale, offset}
//       angle_w1: {column: m1pos, scale: 0.0031831}   # value = scale * unit_factor * raw + offset
//       current_w1: {column: m1cur, unit: A}
//       phi: {column: ang, unit: deg}
//
// Units (each target name has a dimension; a unit of another dimension is an error): time s, ms, us; angle
// rad, deg, rev; length m, cm, mm; angular rate rad/s, deg/s, rpm; speed m/s, mm/s; torque N m, mN m;
// current A, mA; voltage V, mV; duty 1, %.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "omnigen/csv.hpp"
#include "omnigen/fit.hpp"

namespace omnigen {

struct LogMapping {
  struct Column {
    std::string column, unit;
    double scale = 1, offset = 0;
  };
  std::string file;
  Column time{"t", "s", 1, 0};
  std::map<std::string, Column> columns;  // target DESIGN name -> source
};

namespace fitio {

inline std::string dimension_of(const FitModel& m, const std::string& name) {
  auto starts = [&](const char* p) { return name.rfind(p, 0) == 0; };
  if (name == "t") return "time";
  if (name == "x" || name == "y") return "length";
  if (name == "phi" || starts("angle_")) return "angle";
  if (name == "omega" || starts("rate_")) return "angular rate";
  if (name == "v1" || name == "v2") return "speed";
  if (starts("tau_")) return "torque";
  if (starts("current_")) return "current";
  if (starts("voltage_")) return "voltage";
  if (starts("pwm_")) return "duty";
  (void)m;
  return "";
}

inline const std::map<std::string, std::map<std::string, double>>& units() {
  static const std::map<std::string, std::map<std::string, double>> u = {
      {"time", {{"s", 1}, {"ms", 1e-3}, {"us", 1e-6}}},
      {"angle", {{"rad", 1}, {"deg", M_PI / 180}, {"rev", 2 * M_PI}}},
      {"length", {{"m", 1}, {"cm", 1e-2}, {"mm", 1e-3}}},
      {"angular rate", {{"rad/s", 1}, {"deg/s", M_PI / 180}, {"rpm", 2 * M_PI / 60}}},
      {"speed", {{"m/s", 1}, {"mm/s", 1e-3}}},
      {"torque", {{"N m", 1}, {"mN m", 1e-3}}},
      {"current", {{"A", 1}, {"mA", 1e-3}}},
      {"voltage", {{"V", 1}, {"mV", 1e-3}}},
      {"duty", {{"1", 1}, {"%", 1e-2}}}};
  return u;
}

inline std::string where(const std::string& file, const YAML::Node& n) {
  const YAML::Mark mk = n.Mark();
  return file + ":" + std::to_string(mk.line + 1) + ":" + std::to_string(mk.column + 1) + ": error: ";
}

}  // namespace fitio

// Bad log or mapping input (exit status 2); the message names the file, line and column.
struct LogError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline LogMapping read_mapping(const std::string& path, const FitModel& m) {
  LogMapping map;
  map.file = path;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw LogError(path + ": error: cannot open the mapping file");
  } catch (const YAML::ParserException& e) {
    throw LogError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": error: YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw LogError(path + ": error: expected a mapping with keys time, columns");
  auto read_column = [&](const YAML::Node& n, const std::string& target, LogMapping::Column& c) {
    const std::string field = target == "t" ? "time" : "columns." + target;
    if (n.IsScalar()) {
      c.column = n.Scalar();
      return;
    }
    if (!n.IsMap()) throw LogError(fitio::where(path, n) + "field '" + field + "': expected a column name or {column, unit, scale, offset}");
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (k != "column" && k != "unit" && k != "scale" && k != "offset")
        throw LogError(fitio::where(path, it->first) + "field '" + field + "." + k + "': unknown key (valid keys: column, unit, scale, offset)");
    }
    if (!n["column"]) throw LogError(fitio::where(path, n) + "field '" + field + "': missing required field 'column'");
    c.column = n["column"].Scalar();
    if (n["unit"]) {
      c.unit = n["unit"].Scalar();
      const std::string dim = fitio::dimension_of(m, target);
      const auto& table = fitio::units().at(dim);
      if (!table.count(c.unit)) {
        std::string found, valid;
        for (const auto& [d, us] : fitio::units())
          if (us.count(c.unit)) found = d;
        for (const auto& [u, f] : table) valid += (valid.empty() ? "" : ", ") + u;
        throw LogError(fitio::where(path, n["unit"]) + "field '" + field + ".unit': unit '" + c.unit + "'" +
                       (found.empty() ? " is unknown" : " is a unit of " + found) + "; '" + target + "' is " +
                       (dim == "angle" || dim == "angular rate" ? "an " : "a ") + dim + " (expected one of " + valid + ")");
      }
    }
    for (const char* k : {"scale", "offset"})
      if (n[k]) {
        try {
          (std::string(k) == "scale" ? c.scale : c.offset) = n[k].as<double>();
        } catch (const YAML::Exception&) {
          throw LogError(fitio::where(path, n[k]) + "field '" + field + "." + k + "': expected a number, got '" + n[k].Scalar() + "'");
        }
      }
  };
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (k == "time") read_column(it->second, "t", map.time);
    else if (k == "columns") {
      if (!it->second.IsMap()) throw LogError(fitio::where(path, it->second) + "field 'columns': expected a mapping DESIGN name: {column, ...}");
      for (auto c = it->second.begin(); c != it->second.end(); ++c) {
        const std::string target = c->first.Scalar();
        if (fitio::dimension_of(m, target).empty() || target == "t")
          throw LogError(fitio::where(path, c->first) + "field 'columns." + target + "': unknown signal name (expected an input " +
                         (m.input_names.empty() ? std::string("") : m.input_names[0]) + ", angle_<wheel>, rate_<wheel>, x, y, phi, v1, v2 or omega)");
        LogMapping::Column col{"", "", 1, 0};
        col.unit = "";
        read_column(c->second, target, col);
        map.columns[target] = col;
      }
    } else if (k != "description") {
      throw LogError(fitio::where(path, it->first) + "field '" + k + "': unknown key (valid keys: time, columns, description)");
    }
  }
  return map;
}

// Reads one log for model m (through `map` if given): checks times (strictly increasing, enough samples), that
// every input of the model is there and at least one signal to compare with.
inline FitLog read_fit_log(const std::string& path, const FitModel& m, const LogMapping* map) {
  const CsvTable table = read_csv(path);
  FitLog log;
  log.file = path;
  auto column = [&](const LogMapping::Column& c, const std::string& target) {
    if (!table.has(c.column)) {
      std::string have;
      for (const auto& n : table.names) have += (have.empty() ? "" : ", ") + n;
      throw CsvError(path, 1, 0, "missing column '" + c.column + "'" + (c.column == target ? "" : " (mapped to '" + target + "')") +
                                     " (the header has: " + have + ")");
    }
    std::vector<double> v = table.column(c.column);
    double f = 1;
    if (!c.unit.empty()) f = fitio::units().at(fitio::dimension_of(m, target)).at(c.unit);
    for (auto& x : v) x = c.scale * f * x + c.offset;
    return v;
  };
  const LogMapping::Column tcol = map ? map->time : LogMapping::Column{"t", "s", 1, 0};
  if (!table.has(tcol.column)) column(tcol, "t");
  require_increasing(table, tcol.column, 2);
  log.t = column(tcol, "t");
  const size_t need = static_cast<size_t>(2 * smoothing_half_width(log.t) + 1) * 3;
  if (log.t.size() < need)
    throw CsvError(path, table.lines.back(), 0, "too few samples: " + std::to_string(log.t.size()) + " rows; the fit needs at least " +
                                                    std::to_string(need) + " (three smoothing windows of 2 x 50 ms)");
  std::vector<std::string> targets = m.input_names;
  for (const auto& w : m.wheel_names) targets.push_back("angle_" + w), targets.push_back("rate_" + w);
  for (const char* s : {"x", "y", "phi", "v1", "v2", "omega"}) targets.push_back(s);
  for (size_t k = 0; k < targets.size(); ++k) {
    const std::string& tname = targets[k];
    const bool input = k < m.input_names.size();
    if (map && map->columns.count(tname)) log.columns[tname] = column(map->columns.at(tname), tname);
    else if (table.has(tname)) log.columns[tname] = table.column(tname);
    else if (input) column({tname, "", 1, 0}, tname);  // throws: every input is needed
  }
  if (!(has_all(log, "angle_", m.wheel_names) || has_all(log, "rate_", m.wheel_names) || (log.has("x") && log.has("y") && log.has("phi"))))
    throw CsvError(path, 1, 0, "no motion signals: expected all wheel angles (angle_<wheel>), all wheel rates (rate_<wheel>) or the pose (x, y, phi)");
  return log;
}

}  // namespace omnigen
