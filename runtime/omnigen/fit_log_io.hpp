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

//
// Part of the compiled library omnigen::fit (runtime/fit/log_mapping.cpp, log_reader.cpp); yaml-cpp is used there
// only, never in this header.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "omnigen/any_model.hpp"
#include "omnigen/csv.hpp"
#include "omnigen/fit_signals.hpp"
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

// The kind of a DESIGN signal name ("time", "angle", "length", "angular rate", "speed", "torque", "current",
// "voltage", "duty"), or "" for a name that is none of them.
std::string dimension_of(const AnyModel& m, const std::string& name);

// The dimension of each kind of signal (runtime/omnigen/units.hpp): the mapping's units must have it exactly
// (rad counts here: an angle is not a duty cycle).
units::Dimension dimension(const std::string& kind);

// The factor to SI of a mapping's unit for a signal of the given kind; nullopt if the unit is not of that kind.
std::optional<double> unit_factor(const std::string& unit, const std::string& kind);

// A signal name the model has: an input, angle_/rate_ of one of its wheels, or a state name.
bool model_has_signal(const AnyModel& m, const std::string& name);

}  // namespace fitio

// Reads and checks a mapping file for model m (its signal and parameter names). Throws UserError (file:line:column).
LogMapping read_mapping(const std::string& path, const AnyModel& m);

// The log's units row against the mapping: every mapped column with a `unit` must be in that unit there (an
// empty cell says nothing). Spaces are ignored ("N m" = "Nm"). Throws UserError.
void check_units(const std::string& path, const CsvTable& table, const LogMapping& map);

// non_increasing_times: drop. Keeps each row whose time (raw column `name`) is above the last kept row's, drops
// the others from every column; returns how many were dropped.
int drop_non_increasing_rows(CsvTable& table, const std::string& name);

// Reads one log for model m (through `map` if given): checks times (strictly increasing, no gap above the
// mapping's max_gap, enough samples), that every input of the model is there and at least one signal to compare
// with. Throws UserError (file:line:column).
FitLog read_fit_log(const std::string& path, const AnyModel& m, const LogMapping* map);

}  // namespace omnigen
