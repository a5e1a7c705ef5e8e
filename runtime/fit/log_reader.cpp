// Reading a log for identification (omnigen/fit_log_io.hpp): the CSV through its mapping, step by step (time,
// signals, missing readings, motion), each error with the file:line:column of the offending cell.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "omnigen/fit.hpp"
#include "omnigen/fit_log_io.hpp"

namespace omnigen {

namespace fitio {

std::string dimension_of(const AnyModel& m, const std::string& name) {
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
units::Dimension dimension(const std::string& kind) {
  using namespace units::dims;
  static const std::map<std::string, units::Dimension> d = {
      {"time", time}, {"angle", angle}, {"length", length}, {"angular rate", angular_rate}, {"speed", speed},
      {"torque", torque}, {"current", current}, {"voltage", voltage}, {"duty", none}};
  return d.at(kind);
}

// The factor to SI of a mapping's unit for a signal of the given kind; nullopt if the unit is not of that kind.
std::optional<double> unit_factor(const std::string& unit, const std::string& kind) {
  const auto u = units::parse(unit);
  if (!u || u->dim != dimension(kind)) return std::nullopt;
  return u->factor();
}

// A signal name the model has: an input, angle_/rate_ of one of its wheels, or a state name.
bool model_has_signal(const AnyModel& m, const std::string& name) {
  for (const auto& s : m.state_names)
    if (name == s) return true;
  if (std::find(m.input_names.begin(), m.input_names.end(), name) != m.input_names.end()) return true;
  for (const auto& w : m.wheel_names)
    if (name == "angle_" + w || name == "rate_" + w) return true;
  return false;
}

namespace {

// The cells of header row `row` (1-based, blank and comment lines not counted) and where each starts; its line.

// The cells of header row `row` (1-based, blank and comment lines not counted) and where each starts; its line.
long header_row(const std::string& path, const CsvFormat& format, int row, std::vector<std::string>& cells, std::vector<long>& columns) {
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

}  // namespace

}  // namespace fitio

// The log's units row against the mapping: every mapped column with a `unit` must be in that unit there (an
// empty cell says nothing). Spaces are ignored ("N m" = "Nm").
void check_units(const std::string& path, const CsvTable& table, const LogMapping& map) {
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
    throw UserError({path, line, columns[static_cast<size_t>(k)]},
                   "column '" + c.column + "' is in '" + cell + "' (units row " + std::to_string(map.units_row) + "), but the mapping reads it as '" +
                       c.unit + "' for '" + target + "' (" + c.unit_at + "); expected the mapping's unit to match the log");
  };
  check(map.time, "t");
  for (const auto& [target, c] : map.columns) check(c, target);
}

// non_increasing_times: drop. Keeps each row whose time (raw column `name`) is above the last kept row's, drops
// the others from every column; returns how many were dropped.
int drop_non_increasing_rows(CsvTable& table, const std::string& name) {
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

namespace {

// One log being read: its table, the mapping (or none) and the FitLog filled step by step.
struct LogReader {
  const std::string& path;
  const AnyModel& m;
  const LogMapping* map;
  CsvTable table;
  FitLog log;

  UserError missing(const std::string& name, const std::string& why) const;
  std::vector<double> column(const LogMapping::Column& c, const std::string& target) const;
  void read_time();
  void read_signals();
  void mark_missing();
  void require_motion() const;
};

UserError LogReader::missing(const std::string& name, const std::string& why) const {
  std::string have;
  for (const auto& n : table.names) have += (have.empty() ? "" : ", ") + n;
  return UserError({path, table.header_line, 0}, "missing column '" + name + "'" + why + " (the header has: " + have + ")");
}

// A mapped column in SI units: scale x unit factor x raw + offset, with the sign of sign_from.
std::vector<double> LogReader::column(const LogMapping::Column& c, const std::string& target) const {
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
        throw UserError({path, table.lines[r], field_column(table, r, static_cast<size_t>(table.index(c.column)))},
                       "column '" + c.column + "': expected a magnitude >= 0 (the mapping gives '" + target + "' the sign of column '" +
                           c.sign_from + "'), got " + detail::number_text(raw[r]));
      v[r] *= ref[r] > c.dead_band ? 1.0 : ref[r] < -c.dead_band ? -1.0 : 0.0;
    }
  }
  return v;
}

// The time column: increasing (or its non-increasing rows dropped), no gap above max_gap, enough samples.
void LogReader::read_time() {
  const LogMapping::Column tcol = map ? map->time : LogMapping::Column{"t", "s", 1, 0, "", 0, ""};
  if (!table.has(tcol.column)) column(tcol, "t");
  if (map && map->drop_non_increasing) log.dropped_rows = drop_non_increasing_rows(table, tcol.column);
  require_increasing(table, tcol.column, 2);
  log.t = column(tcol, "t");
  if (map && map->max_gap > 0)
    for (size_t r = 1; r < log.t.size(); ++r)
      if (log.t[r] - log.t[r - 1] > map->max_gap)
        throw UserError({path, table.lines[r], field_column(table, r, static_cast<size_t>(table.index(tcol.column)))},
                       "column '" + tcol.column + "': time step of " + detail::number_text(log.t[r] - log.t[r - 1]) + " s since line " +
                           std::to_string(table.lines[r - 1]) + " (t = " + detail::number_text(log.t[r - 1]) + " s, now " +
                           detail::number_text(log.t[r]) + " s); expected a gap of at most " + map->max_gap_text +
                           " (max_gap, " + map->max_gap_at + ")");
  const size_t need = static_cast<size_t>(2 * smoothing_half_width(log.t) + 1) * 3;
  if (log.t.size() < need)
    throw UserError({path, table.lines.back(), 0}, "too few samples: " + std::to_string(log.t.size()) + " rows; the fit needs at least " +
                                                    std::to_string(need) + " (three smoothing windows of 2 x 50 ms)");
}

// Every input (required), and each wheel angle and rate and state the log has (mapped or by its own name).
void LogReader::read_signals() {
  std::vector<std::string> targets = m.input_names;
  for (const auto& w : m.wheel_names) targets.push_back("angle_" + w), targets.push_back("rate_" + w);
  for (const auto& s : m.state_names) targets.push_back(s);
  for (size_t k = 0; k < targets.size(); ++k) {
    const std::string& tname = targets[k];
    const bool input = k < m.input_names.size();
    if (map && map->columns.count(tname)) log.columns[tname] = column(map->columns.at(tname), tname);
    else if (table.has(tname)) log.columns[tname] = table.column(tname);
    else if (input) column({tname, "", 1, 0, "", 0, ""}, tname);  // throws: every input is needed
  }
}

// Missing readings: the column's missing_when, then each rule over several columns.
void LogReader::mark_missing() {
  if (!map) return;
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

// At least one group of motion signals: all wheel angles, all wheel rates or the pose.
void LogReader::require_motion() const {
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
    throw UserError({path, table.header_line, 0},
                   "no motion signals: expected all wheel angles (angle_<wheel>), all wheel rates (rate_<wheel>) or the pose (x, y, phi)" + detail);
  }
}

}  // namespace

FitLog read_fit_log(const std::string& path, const AnyModel& m, const LogMapping* map) {
  LogReader r{path, m, map, read_csv(path, map ? map->format : CsvFormat{}), {}};
  if (map && map->units_row > 0) check_units(path, r.table, *map);
  r.log.file = path;
  r.read_time();
  r.read_signals();
  r.mark_missing();
  r.require_motion();
  return std::move(r.log);
}

}  // namespace omnigen
