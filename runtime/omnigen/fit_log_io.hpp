// Reading logs for identification: a CSV with a header of names (omnigen/csv.hpp), optionally through a YAML
// mapping file that renames columns and converts units into DESIGN names and SI units:
//
//     time: {column: t_ms, unit: ms}          # default: column t, seconds
//     columns:                                # DESIGN name: {column, unit, scale, offset, sign_from}
//       angle_w1: {column: m1pos, scale: 0.0031831}   # value = scale * unit_factor * raw + offset
//       current_w1: {column: m1cur, unit: A, sign_from: m1setvel}   # or sign_from: {column: m1setvel, dead_band: 0.01}
//       phi: {column: ang, unit: deg}
//     delimiter: ";"                          # default ","; also "|" or a tab ("\t")
//     header_rows: 3                          # rows above the data (default 1): e.g. description / unit / name
//     names_row: 3                            # which of them holds the column names (default: the last)
//     max_gap: {value: 0.1, unit: s}          # reject a log whose time step exceeds this (default: no limit)
//     units_row: 2                            # a header row of units: each mapped `unit` must match it
//     non_increasing_times: drop              # error (default) | drop: rows whose time is not above the last
//                                             #   kept one are dropped (counted in FitLog::dropped_rows)
//     missing: [{columns: [ax, ay, alpha], when: 0}]   # signals read from these columns have no reading where
//                                             #   all of them are exactly `when` (raw values)
//
// missing_when (a column key, e.g. phi: {column: alpha, missing_when: 0}): a raw value exactly equal to it is no
// reading; that sample of the signal is marked missing (FitLog::missing), not used as a value. Inputs and the
// time cannot be missing (the simulation needs every input at every step).
//
// sign_from: the column holds magnitudes (>= 0; a negative value is an error), the value takes the sign of the
// raw value of another column: sign(ref) * (scale * unit_factor * raw + offset), sign(0) = 0. The long form
// {column: m1setvel, dead_band: 0.01} counts |ref| <= dead_band (raw units of ref) as 0: set points that are
// rounding residue (-6e-6 rad/s for a wheel meant to stand still) do not decide a sign.
//
// Units (each target name has a dimension; a unit of another dimension is an error): any unit of the table in
// runtime/omnigen/units.hpp with that dimension, e.g. time s, ms, us, ns; angle rad, deg, rev; length m, mm;
// angular rate rad/s, deg/s, rpm; speed m/s, mm/s; torque N m, Nm, mN m; current A, mA; voltage V, mV; duty 1, %.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "omnigen/csv.hpp"
#include "omnigen/fit.hpp"
#include "omnigen/units.hpp"

namespace omnigen {

struct LogMapping {
  struct Column {
    std::string column, unit;
    double scale = 1, offset = 0;
    std::string sign_from;  // empty: the column is signed itself
    double dead_band = 0;   // |sign_from value| <= dead_band gives 0
    std::string unit_at;    // "map.yaml:5:20" of the unit, for a log whose units row disagrees
    bool has_missing_when = false;
    double missing_when = 0;  // raw value that means "no reading"
  };
  // Signals read from any of `columns` (as column or sign_from) are missing where all of them equal `when`.
  struct MissingRule {
    std::vector<std::string> columns;
    double when = 0;
  };
  std::string file;
  Column time{"t", "s", 1, 0, "", 0, ""};
  std::map<std::string, Column> columns;  // target DESIGN name -> source
  CsvFormat format;
  double max_gap = 0;       // s; 0: no limit
  std::string max_gap_at;   // "map.yaml:7:10" of the max_gap key, for the log error
  std::string max_gap_text; // as written, e.g. "100 ms"
  int units_row = 0;        // the header row holding units (0: none)
  bool drop_non_increasing = false;  // non_increasing_times: drop
  std::vector<MissingRule> missing;
  // fit: {free: [p1, p2] | none, set: {p: value}, robust: true, segment: 2}: the fit the mapping was made for
  // (omnisim fit uses each key the command line does not give; --set entries override `set` entry by entry).
  struct FitDefaults {
    bool has_free = false;
    std::vector<std::string> free;  // empty with has_free: none
    std::vector<std::pair<std::string, double>> set;
    bool has_robust = false, robust = false;
    bool has_segment = false;
    double segment = 2;
  } fit;
};

namespace fitio {

inline std::string dimension_of(const AnyModel& m, const std::string& name) {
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

// The dimension of each kind of signal (runtime/omnigen/units.hpp): the mapping's units must have it exactly
// (rad counts here: an angle is not a duty cycle).
inline units::Dimension dimension(const std::string& kind) {
  using namespace units::dims;
  static const std::map<std::string, units::Dimension> d = {
      {"time", time}, {"angle", angle}, {"length", length}, {"angular rate", angular_rate}, {"speed", speed},
      {"torque", torque}, {"current", current}, {"voltage", voltage}, {"duty", none}};
  return d.at(kind);
}

// The factor to SI of a mapping's unit for a signal of the given kind; nullopt if the unit is not of that kind.
inline std::optional<double> unit_factor(const std::string& unit, const std::string& kind) {
  const auto u = units::parse(unit);
  if (!u || u->dim != dimension(kind)) return std::nullopt;
  return u->factor();
}

// A signal name the model has: an input, angle_/rate_ of one of its wheels, or a pose or body-velocity name.
inline bool model_has_signal(const AnyModel& m, const std::string& name) {
  for (const char* s : {"x", "y", "phi", "v1", "v2", "omega"})
    if (name == s) return true;
  if (std::find(m.input_names.begin(), m.input_names.end(), name) != m.input_names.end()) return true;
  for (const auto& w : m.wheel_names)
    if (name == "angle_" + w || name == "rate_" + w) return true;
  return false;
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

inline LogMapping read_mapping(const std::string& path, const AnyModel& m) {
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
      if (k != "column" && k != "unit" && k != "scale" && k != "offset" && ((k != "sign_from" && k != "missing_when") || target == "t"))
        throw LogError(fitio::where(path, it->first) + "field '" + field + "." + k + "': unknown key (valid keys: column, unit, scale, offset" +
                       (target == "t" ? ")" : ", sign_from, missing_when)"));
    }
    if (const YAML::Node mw = n["missing_when"]) {
      if (std::find(m.input_names.begin(), m.input_names.end(), target) != m.input_names.end())
        throw LogError(fitio::where(path, mw) + "field '" + field + ".missing_when': '" + target +
                       "' is an input, and the simulation needs every input at every step; expected missing_when only on measured signals");
      bool ok = mw.IsScalar();
      if (ok) {
        try {
          c.missing_when = mw.as<double>();
        } catch (const YAML::Exception&) {
          ok = false;
        }
      }
      if (!ok || !std::isfinite(c.missing_when))
        throw LogError(fitio::where(path, mw) + "field '" + field + ".missing_when': expected the raw value that means no reading (a number, e.g. 0), got '" +
                       (mw.IsScalar() ? mw.Scalar() : std::string(mw.IsMap() ? "a mapping" : "a list")) + "'");
      c.has_missing_when = true;
    }
    if (!n["column"]) throw LogError(fitio::where(path, n) + "field '" + field + "': missing required field 'column'");
    c.column = n["column"].Scalar();
    if (n["unit"]) {
      c.unit = n["unit"].Scalar();
      c.unit_at = fitio::where(path, n["unit"]);
      c.unit_at.resize(c.unit_at.size() - std::string(": error: ").size());
      const std::string dim = fitio::dimension_of(m, target);
      if (!fitio::unit_factor(c.unit, dim)) {
        const auto parsed = units::parse(c.unit);
        throw LogError(fitio::where(path, n["unit"]) + "field '" + field + ".unit': unit '" + c.unit + "'" +
                       (parsed ? " is " + units::describe(parsed->dim) : std::string(" is unknown")) + "; '" + target + "' is " +
                       units::describe(fitio::dimension(dim)) + " (e.g. " + units::si_name(fitio::dimension(dim)) + ")");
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
    if (const YAML::Node sf = n["sign_from"]) {
      const std::string sfield = field + ".sign_from";
      YAML::Node name;
      name.reset(sf);
      if (sf.IsMap()) {
        for (auto it = sf.begin(); it != sf.end(); ++it)
          if (it->first.Scalar() != "column" && it->first.Scalar() != "dead_band")
            throw LogError(fitio::where(path, it->first) + "field '" + sfield + "." + it->first.Scalar() + "': unknown key (valid keys: column, dead_band)");
        if (!sf["column"]) throw LogError(fitio::where(path, sf) + "field '" + sfield + "': missing required field 'column'");
        name.reset(sf["column"]);
        if (const YAML::Node db = sf["dead_band"]) {
          bool ok = db.IsScalar();
          if (ok) {
            try {
              c.dead_band = db.as<double>();
            } catch (const YAML::Exception&) {
              ok = false;
            }
          }
          if (!ok || !(c.dead_band >= 0) || !std::isfinite(c.dead_band))
            throw LogError(fitio::where(path, db) + "field '" + sfield + ".dead_band': expected a number >= 0 (in the units of the sign column), got '" +
                           (db.IsScalar() ? db.Scalar() : std::string(db.IsMap() ? "a mapping" : "a list")) + "'");
        }
      }
      if (!name.IsScalar() || name.Scalar().empty())
        throw LogError(fitio::where(path, name) + "field '" + sfield + (sf.IsMap() ? ".column" : "") + "': expected the name of the column whose sign '" +
                       target + "' takes (e.g. a set speed), got " +
                       (name.IsScalar() ? std::string("an empty name") : std::string("a ").append(name.IsMap() ? "mapping" : "list")));
      c.sign_from = name.Scalar();
    }
  };
  // A whole number in [lo, hi] (header_rows, names_row).
  auto whole = [&](const YAML::Node& n, const std::string& field, int lo, int hi, const std::string& range) {
    double v = 0;
    bool ok = n.IsScalar();
    if (ok) {
      try {
        v = n.as<double>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok || !(v >= lo && v <= hi) || v != std::floor(v))
      throw LogError(fitio::where(path, n) + "field '" + field + "': expected a whole number " + range + ", got '" +
                     (n.IsScalar() ? n.Scalar() : std::string(n.IsMap() ? "a mapping" : "a list")) + "'");
    return static_cast<int>(v);
  };
  // fit: the recommended fit; parameter names are checked against the model here.
  auto parameter_named = [&](const YAML::Node& n, const std::string& field) {
    if (!n.IsScalar() || m.param(n.Scalar()) < 0) {
      std::string ps;
      for (const auto& q : m.param_names) ps += (ps.empty() ? "" : ", ") + q;
      throw LogError(fitio::where(path, n) + "field '" + field + "': expected a parameter of " + m.name + " (" + ps + "), got '" +
                     (n.IsScalar() ? n.Scalar() : std::string(n.IsMap() ? "a mapping" : "a list")) + "'");
    }
    return n.Scalar();
  };
  auto read_fit_defaults = [&](const YAML::Node& f) {
    if (!f.IsMap()) throw LogError(fitio::where(path, f) + "field 'fit': expected a mapping with keys free, set, robust, segment");
    LogMapping::FitDefaults& d = map.fit;
    for (auto e = f.begin(); e != f.end(); ++e) {
      const std::string key = e->first.Scalar(), field = "fit." + key;
      const YAML::Node v = e->second;
      if (key == "free") {
        d.has_free = true;
        if (v.IsScalar() && v.Scalar() == "none") continue;
        if (!v.IsSequence() || v.size() == 0)
          throw LogError(fitio::where(path, v) + "field 'fit.free': expected a list of parameters [p1, p2, ...] or none");
        for (const auto& q : v) d.free.push_back(parameter_named(q, field));
      } else if (key == "set") {
        if (!v.IsMap()) throw LogError(fitio::where(path, v) + "field 'fit.set': expected a mapping parameter: value");
        for (auto q = v.begin(); q != v.end(); ++q) {
          const std::string name = parameter_named(q->first, field);
          double x = 0;
          bool ok = q->second.IsScalar();
          if (ok) try {
              x = q->second.as<double>();
            } catch (const YAML::Exception&) {
              ok = false;
            }
          if (!ok || !std::isfinite(x))
            throw LogError(fitio::where(path, q->second) + "field 'fit.set." + name + "': expected a number (in SI units), got '" +
                           (q->second.IsScalar() ? q->second.Scalar() : std::string(q->second.IsMap() ? "a mapping" : "a list")) + "'");
          d.set.emplace_back(name, x);
        }
      } else if (key == "robust") {
        bool ok = v.IsScalar();
        if (ok) try {
            d.robust = v.as<bool>();
          } catch (const YAML::Exception&) {
            ok = false;
          }
        if (!ok) throw LogError(fitio::where(path, v) + "field 'fit.robust': expected true or false, got '" + (v.IsScalar() ? v.Scalar() : std::string("a collection")) + "'");
        d.has_robust = true;
      } else if (key == "segment") {
        bool ok = v.IsScalar();
        if (ok) try {
            d.segment = v.as<double>();
          } catch (const YAML::Exception&) {
            ok = false;
          }
        if (!ok || !(d.segment > 0) || !std::isfinite(d.segment))
          throw LogError(fitio::where(path, v) + "field 'fit.segment': expected a positive number of seconds, got '" + (v.IsScalar() ? v.Scalar() : std::string("a collection")) + "'");
        d.has_segment = true;
      } else {
        throw LogError(fitio::where(path, e->first) + "field '" + field + "': unknown key (valid keys: free, set, robust, segment)");
      }
    }
  };
  YAML::Node names_row, units_row;
  bool has_names_row = false, has_units_row = false;
  std::vector<YAML::Node> rule_at;  // each missing rule, for the error below
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string k = it->first.Scalar();
    const YAML::Node v = it->second;  // a copy: it-> returns a proxy, a reference would dangle
    if (k == "time") read_column(v, "t", map.time);
    else if (k == "columns") {
      if (!v.IsMap()) throw LogError(fitio::where(path, v) + "field 'columns': expected a mapping DESIGN name: {column, ...}");
      for (auto c = v.begin(); c != v.end(); ++c) {
        const std::string target = c->first.Scalar();
        if (fitio::dimension_of(m, target).empty() || target == "t" || !fitio::model_has_signal(m, target)) {
          std::string inputs;
          for (const auto& u : m.input_names) inputs += (inputs.empty() ? "" : ", ") + u;
          std::string wheels;
          for (const auto& w : m.wheel_names) wheels += (wheels.empty() ? "" : ", ") + w;
          throw LogError(fitio::where(path, c->first) + "field 'columns." + target + "': model " + m.name +
                         " has no signal '" + target + "' (its inputs: " + inputs + "; angle_<wheel> and rate_<wheel> for the wheels " +
                         wheels + "; x, y, phi, v1, v2, omega)");
        }
        LogMapping::Column col{"", "", 1, 0, "", 0, ""};
        read_column(c->second, target, col);
        map.columns[target] = col;
      }
    } else if (k == "delimiter") {
      const std::string d = v.IsScalar() ? v.Scalar() : std::string();
      if (d.size() != 1 || !CsvFormat::valid_delimiter(d[0]))
        throw LogError(fitio::where(path, v) + "field 'delimiter': expected one of \",\", \";\", \"|\" or a tab (\"\\t\"), got '" +
                       (v.IsScalar() ? detail::shown(d) : std::string(v.IsMap() ? "a mapping" : "a list")) + "'");
      map.format.delimiter = d[0];
    } else if (k == "header_rows") {
      map.format.header_rows = whole(v, "header_rows", 1, 1000, "from 1 to 1000 (the rows above the data)");
    } else if (k == "names_row") {
      names_row.reset(v);
      has_names_row = true;
    } else if (k == "units_row") {
      units_row.reset(v);
      has_units_row = true;
    } else if (k == "max_gap") {
      // {value, unit} or a number of seconds. (Node::reset: assigning a Node would overwrite the one it refers to.)
      YAML::Node value, unit;
      value.reset(v);
      if (v.IsMap()) {
        for (auto q = v.begin(); q != v.end(); ++q)
          if (q->first.Scalar() != "value" && q->first.Scalar() != "unit")
            throw LogError(fitio::where(path, q->first) + "field 'max_gap." + q->first.Scalar() + "': unknown key (valid keys: value, unit)");
        if (!v["value"]) throw LogError(fitio::where(path, v) + "field 'max_gap': missing required field 'value'");
        value.reset(v["value"]);
        if (v["unit"]) unit.reset(v["unit"]);
      }
      double g = 0;
      bool ok = value.IsScalar();
      if (ok) {
        try {
          g = value.as<double>();
        } catch (const YAML::Exception&) {
          ok = false;
        }
      }
      if (!ok || !(g > 0) || !std::isfinite(g))
        throw LogError(fitio::where(path, value) + "field 'max_gap" + (v.IsMap() ? ".value" : "") +
                       "': expected a positive time step (a number, or {value: 0.1, unit: s}), got '" +
                       (value.IsScalar() ? value.Scalar() : std::string(value.IsMap() ? "a mapping" : "a list")) + "'");
      std::string u = "s";
      if (v.IsMap() && v["unit"]) {
        u = unit.IsScalar() ? unit.Scalar() : std::string();
        if (!fitio::unit_factor(u, "time"))
          throw LogError(fitio::where(path, unit) + "field 'max_gap.unit': expected a unit of time (s, ms, us, ns, min), got '" +
                         (unit.IsScalar() ? u : std::string(unit.IsMap() ? "a mapping" : "a list")) + "'");
      }
      map.max_gap = g * *fitio::unit_factor(u, "time");
      map.max_gap_text = value.Scalar() + " " + u;
      map.max_gap_at = fitio::where(path, it->first);
      map.max_gap_at.resize(map.max_gap_at.size() - std::string(": error: ").size());
    } else if (k == "non_increasing_times") {
      const std::string w = v.IsScalar() ? v.Scalar() : std::string();
      if (w != "error" && w != "drop")
        throw LogError(fitio::where(path, v) + "field 'non_increasing_times': expected 'error' (refuse the log) or 'drop' (drop each row whose time is not above the last kept one), got '" +
                       (v.IsScalar() ? w : std::string(v.IsMap() ? "a mapping" : "a list")) + "'");
      map.drop_non_increasing = w == "drop";
    } else if (k == "missing") {
      if (!v.IsSequence())
        throw LogError(fitio::where(path, v) + "field 'missing': expected a list of rules {columns: [c1, c2, ...], when: 0}");
      for (size_t q = 0; q < v.size(); ++q) {
        const YAML::Node r = v[q];
        const std::string field = "missing[" + std::to_string(q) + "]";
        if (!r.IsMap()) throw LogError(fitio::where(path, r) + "field '" + field + "': expected {columns: [c1, c2, ...], when: 0}");
        for (auto e = r.begin(); e != r.end(); ++e)
          if (e->first.Scalar() != "columns" && e->first.Scalar() != "when")
            throw LogError(fitio::where(path, e->first) + "field '" + field + "." + e->first.Scalar() + "': unknown key (valid keys: columns, when)");
        for (const char* key : {"columns", "when"})
          if (!r[key]) throw LogError(fitio::where(path, r) + "field '" + field + "': missing required field '" + key + "'");
        LogMapping::MissingRule rule;
        const YAML::Node cs = r["columns"];
        if (!cs.IsSequence() || cs.size() == 0)
          throw LogError(fitio::where(path, cs) + "field '" + field + ".columns': expected a non-empty list of log column names");
        for (const auto& c : cs) {
          if (!c.IsScalar() || c.Scalar().empty())
            throw LogError(fitio::where(path, c) + "field '" + field + ".columns': expected a log column name, got " +
                           (c.IsScalar() ? std::string("an empty name") : std::string("a ").append(c.IsMap() ? "mapping" : "list")));
          rule.columns.push_back(c.Scalar());
        }
        const YAML::Node wn = r["when"];
        bool ok = wn.IsScalar();
        if (ok) {
          try {
            rule.when = wn.as<double>();
          } catch (const YAML::Exception&) {
            ok = false;
          }
        }
        if (!ok || !std::isfinite(rule.when))
          throw LogError(fitio::where(path, wn) + "field '" + field + ".when': expected the raw value that means no reading (a number, e.g. 0), got '" +
                         (wn.IsScalar() ? wn.Scalar() : std::string(wn.IsMap() ? "a mapping" : "a list")) + "'");
        rule_at.push_back(r);
        map.missing.push_back(rule);
      }
    } else if (k == "fit") {
      read_fit_defaults(v);
    } else if (k != "description") {
      throw LogError(fitio::where(path, it->first) + "field '" + k +
                     "': unknown key (valid keys: time, columns, delimiter, header_rows, names_row, units_row, max_gap, non_increasing_times, missing, fit, description)");
    }
  }
  // A missing rule must concern a measured signal: one of its columns mapped (as column or sign_from) to a
  // signal that is not an input (whatever the order of `missing` and `columns` in the file).
  for (size_t q = 0; q < map.missing.size(); ++q) {
    bool used = false;
    for (const auto& [target, c] : map.columns) {
      const auto& cs = map.missing[q].columns;
      const bool reads = std::find(cs.begin(), cs.end(), c.column) != cs.end() || std::find(cs.begin(), cs.end(), c.sign_from) != cs.end();
      if (!reads) continue;
      if (std::find(m.input_names.begin(), m.input_names.end(), target) != m.input_names.end())
        throw LogError(fitio::where(path, rule_at[q]) + "field 'missing[" + std::to_string(q) + "]': column '" + c.column + "' is read for the input '" + target +
                       "', and the simulation needs every input at every step; expected columns of measured signals only");
      used = true;
    }
    if (!used)
      throw LogError(fitio::where(path, rule_at[q]) + "field 'missing[" + std::to_string(q) +
                     "]': none of its columns is mapped to a signal under 'columns'; expected at least one (the rule would mark nothing)");
  }
  // names_row after header_rows, whatever their order in the file; default: the last header row.
  map.format.names_row = map.format.header_rows;
  if (has_names_row)
    map.format.names_row = whole(names_row, "names_row", 1, map.format.header_rows,
                                 "from 1 to header_rows (" + std::to_string(map.format.header_rows) + ")");
  if (has_units_row) {
    map.units_row = whole(units_row, "units_row", 1, map.format.header_rows,
                          "from 1 to header_rows (" + std::to_string(map.format.header_rows) + ")");
    if (map.units_row == map.format.names_row)
      throw LogError(fitio::where(path, units_row) + "field 'units_row': the units row cannot be the names row (" +
                     std::to_string(map.format.names_row) + ")");
  }
  return map;
}

// Reads one log for model m (through `map` if given): checks times (strictly increasing, no gap above the
// mapping's max_gap, enough samples), that every input of the model is there and at least one signal to compare
// with.
namespace fitio {

// The cells of header row `row` (1-based, blank and comment lines not counted) and where each starts; its line.
inline long header_row(const std::string& path, const CsvFormat& format, int row, std::vector<std::string>& cells, std::vector<long>& columns) {
  std::ifstream in(path, std::ios::binary);
  std::string text;
  long line = 0;
  for (int seen = 0; std::getline(in, text);) {
    ++line;
    if (line == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const std::string_view t = detail::trim(text);
    if (t.empty() || t.front() == '#') continue;
    if (++seen < row) continue;
    std::vector<std::string_view> fields;
    detail::split(text, fields, columns, format.delimiter);
    cells.assign(fields.begin(), fields.end());
    return line;
  }
  return 0;
}

}  // namespace fitio

// The log's units row against the mapping: every mapped column with a `unit` must be in that unit there (an
// empty cell says nothing). Spaces are ignored ("N m" = "Nm").
inline void check_units(const std::string& path, const CsvTable& table, const LogMapping& map) {
  std::vector<std::string> cells;
  std::vector<long> columns;
  const long line = fitio::header_row(path, map.format, map.units_row, cells, columns);
  auto bare = [](std::string u) {
    u.erase(std::remove(u.begin(), u.end(), ' '), u.end());
    return u;
  };
  auto check = [&](const LogMapping::Column& c, const std::string& target) {
    const int k = table.index(c.column);
    if (c.unit.empty() || k < 0 || static_cast<size_t>(k) >= cells.size()) return;
    const std::string cell(detail::trim(cells[static_cast<size_t>(k)]));
    if (cell.empty() || bare(cell) == bare(c.unit)) return;
    throw CsvError(path, line, columns[static_cast<size_t>(k)],
                   "column '" + c.column + "' is in '" + cell + "' (units row " + std::to_string(map.units_row) + "), but the mapping reads it as '" +
                       c.unit + "' for '" + target + "' (" + c.unit_at + "); expected the mapping's unit to match the log");
  };
  check(map.time, "t");
  for (const auto& [target, c] : map.columns) check(c, target);
}

// non_increasing_times: drop. Keeps each row whose time (raw column `name`) is above the last kept row's, drops
// the others from every column; returns how many were dropped.
inline int drop_non_increasing_rows(CsvTable& table, const std::string& name) {
  const std::vector<double> t = table.column(name);
  std::vector<size_t> keep;
  for (size_t r = 0; r < t.size(); ++r)
    if (keep.empty() || t[r] > t[keep.back()]) keep.push_back(r);
  const int dropped = static_cast<int>(t.size() - keep.size());
  if (dropped == 0) return 0;
  for (auto& col : table.columns) {
    std::vector<double> kept;
    for (size_t r : keep) kept.push_back(col[r]);
    col = std::move(kept);
  }
  std::vector<long> lines;
  for (size_t r : keep) lines.push_back(table.lines[r]);
  table.lines = std::move(lines);
  return dropped;
}

inline FitLog read_fit_log(const std::string& path, const AnyModel& m, const LogMapping* map) {
  CsvTable table = read_csv(path, map ? map->format : CsvFormat{});
  if (map && map->units_row > 0) check_units(path, table, *map);
  FitLog log;
  log.file = path;
  auto missing = [&](const std::string& name, const std::string& why) {
    std::string have;
    for (const auto& n : table.names) have += (have.empty() ? "" : ", ") + n;
    return CsvError(path, table.header_line, 0, "missing column '" + name + "'" + why + " (the header has: " + have + ")");
  };
  auto column = [&](const LogMapping::Column& c, const std::string& target) {
    if (!table.has(c.column)) throw missing(c.column, c.column == target ? "" : " (mapped to '" + target + "')");
    std::vector<double> v = table.column(c.column);
    double f = 1;
    if (!c.unit.empty()) f = *fitio::unit_factor(c.unit, fitio::dimension_of(m, target));
    for (auto& x : v) x = c.scale * f * x + c.offset;
    if (!c.sign_from.empty()) {
      if (!table.has(c.sign_from)) throw missing(c.sign_from, " (sign_from of '" + target + "')");
      const std::vector<double>& raw = table.column(c.column);
      const std::vector<double>& ref = table.column(c.sign_from);
      for (size_t r = 0; r < v.size(); ++r) {
        if (raw[r] < 0)
          throw CsvError(path, table.lines[r], field_column(table, r, static_cast<size_t>(table.index(c.column))),
                         "column '" + c.column + "': expected a magnitude >= 0 (the mapping gives '" + target + "' the sign of column '" +
                             c.sign_from + "'), got " + detail::number_text(raw[r]));
        v[r] *= ref[r] > c.dead_band ? 1.0 : ref[r] < -c.dead_band ? -1.0 : 0.0;
      }
    }
    return v;
  };
  const LogMapping::Column tcol = map ? map->time : LogMapping::Column{"t", "s", 1, 0, "", 0, ""};
  if (!table.has(tcol.column)) column(tcol, "t");
  if (map && map->drop_non_increasing) log.dropped_rows = drop_non_increasing_rows(table, tcol.column);
  require_increasing(table, tcol.column, 2);
  log.t = column(tcol, "t");
  if (map && map->max_gap > 0)
    for (size_t r = 1; r < log.t.size(); ++r)
      if (log.t[r] - log.t[r - 1] > map->max_gap)
        throw CsvError(path, table.lines[r], field_column(table, r, static_cast<size_t>(table.index(tcol.column))),
                       "column '" + tcol.column + "': time step of " + detail::number_text(log.t[r] - log.t[r - 1]) + " s since line " +
                           std::to_string(table.lines[r - 1]) + " (t = " + detail::number_text(log.t[r - 1]) + " s, now " +
                           detail::number_text(log.t[r]) + " s); expected a gap of at most " + map->max_gap_text +
                           " (max_gap, " + map->max_gap_at + ")");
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
    else if (input) column({tname, "", 1, 0, "", 0, ""}, tname);  // throws: every input is needed
  }
  // Missing readings: the column's missing_when, then each rule over several columns.
  if (map) {
    for (const auto& [target, c] : map->columns) {
      if (!c.has_missing_when || !log.has(target)) continue;
      const std::vector<double>& raw = table.column(c.column);
      std::vector<char>& miss = log.missing[target];
      miss.resize(raw.size(), 0);
      for (size_t r = 0; r < raw.size(); ++r) miss[r] |= raw[r] == c.missing_when;
    }
    for (const auto& rule : map->missing) {
      std::vector<const std::vector<double>*> raw;
      for (const auto& name : rule.columns) {
        if (!table.has(name)) throw missing(name, " (a column of a 'missing' rule)");
        raw.push_back(&table.column(name));
      }
      for (const auto& [target, c] : map->columns) {
        const auto& cs = rule.columns;
        if (!log.has(target) || (std::find(cs.begin(), cs.end(), c.column) == cs.end() && std::find(cs.begin(), cs.end(), c.sign_from) == cs.end()))
          continue;
        std::vector<char>& miss = log.missing[target];
        miss.resize(log.t.size(), 0);
        for (size_t r = 0; r < log.t.size(); ++r) {
          bool all = true;
          for (const auto* col : raw) all = all && (*col)[r] == rule.when;
          miss[r] |= all;
        }
      }
    }
  }
  if (!(has_all(log, "angle_", m.wheel_names) || has_all(log, "rate_", m.wheel_names) || (log.has("x") && log.has("y") && log.has("phi")))) {
    // Name what is missing of the most complete group (a log with three of four angles lacks one angle).
    std::vector<std::vector<std::string>> groups(3);
    for (const auto& w : m.wheel_names) groups[0].push_back("angle_" + w), groups[1].push_back("rate_" + w);
    groups[2] = {"x", "y", "phi"};
    std::string detail;
    size_t best_have = 0;
    for (const auto& g : groups) {
      std::vector<std::string> have, lack;
      for (const auto& s : g) (log.has(s) ? have : lack).push_back(s);
      if (have.size() <= best_have) continue;
      best_have = have.size();
      auto list = [](const std::vector<std::string>& v) {
        std::string s;
        for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
        return s;
      };
      detail = ": " + list(lack) + (lack.size() == 1 ? " is" : " are") + " missing; the log has " + list(have);
    }
    throw CsvError(path, table.header_line, 0,
                   "no motion signals: expected all wheel angles (angle_<wheel>), all wheel rates (rate_<wheel>) or the pose (x, y, phi)" + detail);
  }
  return log;
}

}  // namespace omnigen
