// Reading a log mapping file (omnigen/fit_log_io.hpp): one function per key of the file, each with the
// file:line:column of what it rejects.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "omnigen/fit_log_io.hpp"

namespace omnigen {

namespace fitio {

SourcePos at(const std::string& file, const YAML::Node& n) {
  const YAML::Mark mk = n.Mark();
  return {file, mk.line + 1, mk.column + 1};
}

// "map.yaml:5:20", for a message about a log that points back at the mapping.
std::string where(const std::string& file, const YAML::Node& n) {
  const SourcePos p = at(file, n);
  return p.file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
}

}  // namespace fitio

namespace {

// The mapping being read, with the file and the model its names are checked against.
struct MappingReader {
  const std::string& path;
  const AnyModel& m;
  LogMapping& map;
  YAML::Node names_row, units_row;
  bool has_names_row = false, has_units_row = false;
  std::vector<YAML::Node> rule_at;  // each missing rule, for the errors of check_missing_rules

  YAML::Node load();
  void key(const std::string& k, const YAML::Node& name, const YAML::Node& v);
  void read_column(const YAML::Node& n, const std::string& target, LogMapping::Column& c);
  int whole(const YAML::Node& n, const std::string& field, int lo, int hi, const std::string& range);
  std::string parameter_named(const YAML::Node& n, const std::string& field);
  void read_fit_defaults(const YAML::Node& f);
  void read_columns(const YAML::Node& v);
  void read_delimiter(const YAML::Node& v);
  void read_max_gap(const YAML::Node& name, const YAML::Node& v);
  void read_non_increasing_times(const YAML::Node& v);
  void read_missing(const YAML::Node& v);
  void check_missing_rules();
  void read_rows();
};

// The YAML document, a mapping.
YAML::Node MappingReader::load() {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw UserError({path}, "cannot open the mapping file");
  } catch (const YAML::ParserException& e) {
    throw UserError({path, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw UserError({path}, "expected a mapping with keys time, columns");
  return root;
}

// One top-level key of the file (`name` its node, for the position of an error).
void MappingReader::key(const std::string& k, const YAML::Node& name, const YAML::Node& v) {
  if (k == "time") read_column(v, "t", map.time);
  else if (k == "columns") read_columns(v);
  else if (k == "delimiter") read_delimiter(v);
  else if (k == "header_rows") map.format.header_rows = whole(v, "header_rows", 1, 1000, "from 1 to 1000 (the rows above the data)");
  else if (k == "names_row") names_row.reset(v), has_names_row = true;
  else if (k == "units_row") units_row.reset(v), has_units_row = true;
  else if (k == "max_gap") read_max_gap(name, v);
  else if (k == "non_increasing_times") read_non_increasing_times(v);
  else if (k == "missing") read_missing(v);
  else if (k == "fit") read_fit_defaults(v);
  else if (k != "description")
    throw UserError(fitio::at(path, name), k,
                   "unknown key (valid keys: time, columns, delimiter, header_rows, names_row, units_row, max_gap, non_increasing_times, missing, fit, description)");
}

// A column: its name, or {column, unit, scale, offset, sign_from, missing_when}.
void MappingReader::read_column(const YAML::Node& n, const std::string& target, LogMapping::Column& c) {
  const std::string field = target == "t" ? "time" : "columns." + target;
  if (n.IsScalar()) {
    c.column = n.Scalar();
    return;
  }
  if (!n.IsMap()) throw UserError(fitio::at(path, n), field, "expected a column name or {column, unit, scale, offset}");
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (k != "column" && k != "unit" && k != "scale" && k != "offset" && ((k != "sign_from" && k != "missing_when") || target == "t"))
      throw UserError(fitio::at(path, it->first), field + "." + k, std::string("unknown key (valid keys: column, unit, scale, offset") +
                     (target == "t" ? ")" : ", sign_from, missing_when)"));
  }
  if (const YAML::Node mw = n["missing_when"]) {
    if (std::find(m.input_names.begin(), m.input_names.end(), target) != m.input_names.end())
      throw UserError(fitio::at(path, mw), field + ".missing_when", "'" + target +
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
      throw UserError(fitio::at(path, mw), field + ".missing_when", "expected the raw value that means no reading (a number, e.g. 0), got '" +
                     (mw.IsScalar() ? mw.Scalar() : std::string(mw.IsMap() ? "a mapping" : "a list")) + "'");
    c.has_missing_when = true;
  }
  if (!n["column"]) throw UserError(fitio::at(path, n), field, "missing required field 'column'");
  c.column = n["column"].Scalar();
  if (n["unit"]) {
    c.unit = n["unit"].Scalar();
    c.unit_at = fitio::where(path, n["unit"]);
    const std::string dim = fitio::dimension_of(m, target);
    if (!fitio::unit_factor(c.unit, dim)) {
      const auto parsed = units::parse(c.unit);
      throw UserError(fitio::at(path, n["unit"]), field + ".unit", "unit '" + c.unit + "'" +
                     (parsed ? " is " + units::describe(parsed->dim) : std::string(" is unknown")) + "; '" + target + "' is " +
                     units::describe(fitio::dimension(dim)) + " (e.g. " + units::si_name(fitio::dimension(dim)) + ")");
    }
  }
  for (const char* k : {"scale", "offset"})
    if (n[k]) {
      try {
        (std::string(k) == "scale" ? c.scale : c.offset) = n[k].as<double>();
      } catch (const YAML::Exception&) {
        throw UserError(fitio::at(path, n[k]), field + "." + k, "expected a number, got '" + n[k].Scalar() + "'");
      }
    }
  if (const YAML::Node sf = n["sign_from"]) {
    const std::string sfield = field + ".sign_from";
    YAML::Node name;
    name.reset(sf);
    if (sf.IsMap()) {
      for (auto it = sf.begin(); it != sf.end(); ++it)
        if (it->first.Scalar() != "column" && it->first.Scalar() != "dead_band")
          throw UserError(fitio::at(path, it->first), sfield + "." + it->first.Scalar(), "unknown key (valid keys: column, dead_band)");
      if (!sf["column"]) throw UserError(fitio::at(path, sf), sfield, "missing required field 'column'");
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
          throw UserError(fitio::at(path, db), sfield + ".dead_band", "expected a number >= 0 (in the units of the sign column), got '" +
                         (db.IsScalar() ? db.Scalar() : std::string(db.IsMap() ? "a mapping" : "a list")) + "'");
      }
    }
    if (!name.IsScalar() || name.Scalar().empty())
      throw UserError(fitio::at(path, name), sfield + (sf.IsMap() ? ".column" : ""), "expected the name of the column whose sign '" +
                     target + "' takes (e.g. a set speed), got " +
                     (name.IsScalar() ? std::string("an empty name") : std::string("a ").append(name.IsMap() ? "mapping" : "list")));
    c.sign_from = name.Scalar();
  }
}

// A whole number in [lo, hi] (header_rows, names_row).
int MappingReader::whole(const YAML::Node& n, const std::string& field, int lo, int hi, const std::string& range) {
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
    throw UserError(fitio::at(path, n), field, "expected a whole number " + range + ", got '" +
                   (n.IsScalar() ? n.Scalar() : std::string(n.IsMap() ? "a mapping" : "a list")) + "'");
  return static_cast<int>(v);
}

// fit: the recommended fit; parameter names are checked against the model here.
std::string MappingReader::parameter_named(const YAML::Node& n, const std::string& field) {
  if (!n.IsScalar() || m.param(n.Scalar()) < 0) {
    std::string ps;
    for (const auto& q : m.param_names) ps += (ps.empty() ? "" : ", ") + q;
    throw UserError(fitio::at(path, n), field, "expected a parameter of " + m.name + " (" + ps + "), got '" +
                   (n.IsScalar() ? n.Scalar() : std::string(n.IsMap() ? "a mapping" : "a list")) + "'");
  }
  return n.Scalar();
}

void MappingReader::read_fit_defaults(const YAML::Node& f) {
  if (!f.IsMap()) throw UserError(fitio::at(path, f), "fit", "expected a mapping with keys free, set, robust, segment");
  LogMapping::FitDefaults& d = map.fit;
  for (auto e = f.begin(); e != f.end(); ++e) {
    const std::string key = e->first.Scalar(), field = "fit." + key;
    const YAML::Node v = e->second;
    if (key == "free") {
      d.has_free = true;
      if (v.IsScalar() && v.Scalar() == "none") continue;
      if (!v.IsSequence() || v.size() == 0)
        throw UserError(fitio::at(path, v), "fit.free", "expected a list of parameters [p1, p2, ...] or none");
      for (const auto& q : v) d.free.push_back(parameter_named(q, field));
    } else if (key == "set") {
      if (!v.IsMap()) throw UserError(fitio::at(path, v), "fit.set", "expected a mapping parameter: value");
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
          throw UserError(fitio::at(path, q->second), "fit.set." + name, "expected a number (in SI units), got '" +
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
      if (!ok) throw UserError(fitio::at(path, v), "fit.robust", "expected true or false, got '" + (v.IsScalar() ? v.Scalar() : std::string("a collection")) + "'");
      d.has_robust = true;
    } else if (key == "segment") {
      bool ok = v.IsScalar();
      if (ok) try {
          d.segment = v.as<double>();
        } catch (const YAML::Exception&) {
          ok = false;
        }
      if (!ok || !(d.segment > 0) || !std::isfinite(d.segment))
        throw UserError(fitio::at(path, v), "fit.segment", "expected a positive number of seconds, got '" + (v.IsScalar() ? v.Scalar() : std::string("a collection")) + "'");
      d.has_segment = true;
    } else {
      throw UserError(fitio::at(path, e->first), field, "unknown key (valid keys: free, set, robust, segment)");
    }
  }
}

void MappingReader::read_columns(const YAML::Node& v) {
  if (!v.IsMap()) throw UserError(fitio::at(path, v), "columns", "expected a mapping DESIGN name: {column, ...}");
  for (auto c = v.begin(); c != v.end(); ++c) {
    const std::string target = c->first.Scalar();
    if (fitio::dimension_of(m, target).empty() || target == "t" || !fitio::model_has_signal(m, target)) {
      std::string inputs;
      for (const auto& u : m.input_names) inputs += (inputs.empty() ? "" : ", ") + u;
      std::string wheels;
      for (const auto& w : m.wheel_names) wheels += (wheels.empty() ? "" : ", ") + w;
      throw UserError(fitio::at(path, c->first), "columns." + target, "model " + m.name +
                     " has no signal '" + target + "' (its inputs: " + inputs + "; angle_<wheel> and rate_<wheel> for the wheels " +
                     wheels + "; x, y, phi, v1, v2, omega)");
    }
    LogMapping::Column col{"", "", 1, 0, "", 0, ""};
    read_column(c->second, target, col);
    map.columns[target] = col;
  }
}

void MappingReader::read_delimiter(const YAML::Node& v) {
  const std::string d = v.IsScalar() ? v.Scalar() : std::string();
  if (d.size() != 1 || !CsvFormat::valid_delimiter(d[0]))
    throw UserError(fitio::at(path, v), "delimiter", "expected one of \",\", \";\", \"|\" or a tab (\"\\t\"), got '" +
                   (v.IsScalar() ? detail::shown(d) : std::string(v.IsMap() ? "a mapping" : "a list")) + "'");
  map.format.delimiter = d[0];
}

void MappingReader::read_max_gap(const YAML::Node& name, const YAML::Node& v) {
  // {value, unit} or a number of seconds. (Node::reset: assigning a Node would overwrite the one it refers to.)
  YAML::Node value, unit;
  value.reset(v);
  if (v.IsMap()) {
    for (auto q = v.begin(); q != v.end(); ++q)
      if (q->first.Scalar() != "value" && q->first.Scalar() != "unit")
        throw UserError(fitio::at(path, q->first), "max_gap." + q->first.Scalar(), "unknown key (valid keys: value, unit)");
    if (!v["value"]) throw UserError(fitio::at(path, v), "max_gap", "missing required field 'value'");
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
    throw UserError(fitio::at(path, value), std::string("max_gap") + (v.IsMap() ? ".value" : ""),
                   "expected a positive time step (a number, or {value: 0.1, unit: s}), got '" +
                   (value.IsScalar() ? value.Scalar() : std::string(value.IsMap() ? "a mapping" : "a list")) + "'");
  std::string u = "s";
  if (v.IsMap() && v["unit"]) {
    u = unit.IsScalar() ? unit.Scalar() : std::string();
    if (!fitio::unit_factor(u, "time"))
      throw UserError(fitio::at(path, unit), "max_gap.unit", "expected a unit of time (s, ms, us, ns, min), got '" +
                     (unit.IsScalar() ? u : std::string(unit.IsMap() ? "a mapping" : "a list")) + "'");
  }
  map.max_gap = g * *fitio::unit_factor(u, "time");
  map.max_gap_text = value.Scalar() + " " + u;
  map.max_gap_at = fitio::where(path, name);
}

void MappingReader::read_non_increasing_times(const YAML::Node& v) {
  const std::string w = v.IsScalar() ? v.Scalar() : std::string();
  if (w != "error" && w != "drop")
    throw UserError(fitio::at(path, v), "non_increasing_times", "expected 'error' (refuse the log) or 'drop' (drop each row whose time is not above the last kept one), got '" +
                   (v.IsScalar() ? w : std::string(v.IsMap() ? "a mapping" : "a list")) + "'");
  map.drop_non_increasing = w == "drop";
}

void MappingReader::read_missing(const YAML::Node& v) {
  if (!v.IsSequence())
    throw UserError(fitio::at(path, v), "missing", "expected a list of rules {columns: [c1, c2, ...], when: 0}");
  for (size_t q = 0; q < v.size(); ++q) {
    const YAML::Node r = v[q];
    const std::string field = "missing[" + std::to_string(q) + "]";
    if (!r.IsMap()) throw UserError(fitio::at(path, r), field, "expected {columns: [c1, c2, ...], when: 0}");
    for (auto e = r.begin(); e != r.end(); ++e)
      if (e->first.Scalar() != "columns" && e->first.Scalar() != "when")
        throw UserError(fitio::at(path, e->first), field + "." + e->first.Scalar(), "unknown key (valid keys: columns, when)");
    for (const char* key : {"columns", "when"})
      if (!r[key]) throw UserError(fitio::at(path, r), field, std::string("missing required field '") + key + "'");
    LogMapping::MissingRule rule;
    const YAML::Node cs = r["columns"];
    if (!cs.IsSequence() || cs.size() == 0)
      throw UserError(fitio::at(path, cs), field + ".columns", "expected a non-empty list of log column names");
    for (const auto& c : cs) {
      if (!c.IsScalar() || c.Scalar().empty())
        throw UserError(fitio::at(path, c), field + ".columns", "expected a log column name, got " +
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
      throw UserError(fitio::at(path, wn), field + ".when", "expected the raw value that means no reading (a number, e.g. 0), got '" +
                     (wn.IsScalar() ? wn.Scalar() : std::string(wn.IsMap() ? "a mapping" : "a list")) + "'");
    rule_at.push_back(r);
    map.missing.push_back(rule);
  }
}

// A missing rule must concern a measured signal: one of its columns mapped (as column or sign_from) to a
// signal that is not an input (whatever the order of `missing` and `columns` in the file).
void MappingReader::check_missing_rules() {
for (size_t q = 0; q < map.missing.size(); ++q) {
  bool used = false;
  for (const auto& [target, c] : map.columns) {
    const auto& cs = map.missing[q].columns;
    const bool reads = std::find(cs.begin(), cs.end(), c.column) != cs.end() || std::find(cs.begin(), cs.end(), c.sign_from) != cs.end();
    if (!reads) continue;
    if (std::find(m.input_names.begin(), m.input_names.end(), target) != m.input_names.end())
      throw UserError(fitio::at(path, rule_at[q]), "missing[" + std::to_string(q) + "]", "column '" + c.column + "' is read for the input '" + target +
                     "', and the simulation needs every input at every step; expected columns of measured signals only");
    used = true;
  }
  if (!used)
    throw UserError(fitio::at(path, rule_at[q]), "missing[" + std::to_string(q) + "]",
                   "none of its columns is mapped to a signal under 'columns'; expected at least one (the rule would mark nothing)");
}
}

// names_row after header_rows, whatever their order in the file; default: the last header row.
void MappingReader::read_rows() {
map.format.names_row = map.format.header_rows;
if (has_names_row)
  map.format.names_row = whole(names_row, "names_row", 1, map.format.header_rows,
                               "from 1 to header_rows (" + std::to_string(map.format.header_rows) + ")");
if (has_units_row) {
  map.units_row = whole(units_row, "units_row", 1, map.format.header_rows,
                        "from 1 to header_rows (" + std::to_string(map.format.header_rows) + ")");
  if (map.units_row == map.format.names_row)
    throw UserError(fitio::at(path, units_row), "units_row", "the units row cannot be the names row (" +
                   std::to_string(map.format.names_row) + ")");
}
}

}  // namespace

LogMapping read_mapping(const std::string& path, const AnyModel& m) {
  LogMapping map;
  map.file = path;
  MappingReader r{path, m, map, {}, {}, false, false, {}};
  const YAML::Node root = r.load();
  for (auto it = root.begin(); it != root.end(); ++it) {
    const YAML::Node v = it->second;  // a copy: it-> returns a proxy, a reference would dangle
    r.key(it->first.Scalar(), it->first, v);
  }
  r.check_missing_rules();
  r.read_rows();
  return map;
}

}  // namespace omnigen
