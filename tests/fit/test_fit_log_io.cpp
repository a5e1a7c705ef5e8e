// Logs for omnisim fit through a YAML mapping (runtime/omnigen/fit_log_io.hpp): the keys for other loggers'
// files (delimiter, header_rows, names_row, sign_from, max_gap) on small hand-written logs whose converted values
// are worked out here from the raw numbers, every mapping error and every log error with its exact
// file:line:column message, and one row of a real Robotino log read through docs/fit/robotino_map.yaml.
#include "omnigen/fit_log_io.hpp"
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "robotino.hpp"

namespace {

const std::string kDir = "/tmp/omnigen_test_logio_" + std::to_string(::getpid()) + "_";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = kDir + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

const omnigen::AnyModel& robotino() {
  static const omnigen::AnyModel m = omnigen::any_model(omnigen::models::robotino::table);
  return m;
}

// The error read_mapping gives for `yaml` (written to kDir + name), "" if none.
std::string map_error(const std::string& name, const std::string& yaml) {
  const std::string path = write_temp(name, yaml);
  std::string what;
  try {
    omnigen::read_mapping(path, robotino());
  } catch (const omnigen::UserError& e) {
    what = e.what();
  }
  std::remove(path.c_str());
  return what;
}

// The error read_fit_log gives for the log `csv` through the mapping `yaml`, "" if none.
std::string log_error(const std::string& name, const std::string& csv, const std::string& yaml) {
  const std::string log = write_temp(name + ".csv", csv), map = write_temp(name + ".yaml", yaml);
  std::string what;
  try {
    const omnigen::LogMapping mapping = omnigen::read_mapping(map, robotino());
    omnigen::read_fit_log(log, robotino(), &mapping);
  } catch (const omnigen::UserError& e) {
    what = e.what();
  }
  std::remove(log.c_str());
  std::remove(map.c_str());
  return what;
}

// A Robotino-style log of `rows` rows every 30 ms: ';', a trailing ';', description / unit / name rows.
// m1cur is 0.5 A with a set speed alternating in sign, m2cur 0.25 A with set speed 0 on even rows, m3cur 1 A
// with set speed +20 (-6e-6 on row 5: rounding residue); m1pos = 10 k, m2pos = -5 k, m3pos = 3 k ticks;
// ypos = 100 + k pix, ang = 350 + k deg.
std::string robotino_log(int rows, int gap_after = -1, double gap_ms = 0) {
  std::string s = "Time;Motor 1 set speed;Motor 2 set speed;Motor 3 set speed;Motor 1 position;Motor 2 position;"
                  "Motor 3 position;Motor 1 current;Motor 2 current;Motor 3 current;Y;Angle;\n"
                  "ms;rad/s;rad/s;rad/s;ticks;ticks;ticks;A;A;A;pix;deg;\n"
                  "t;m1setvel;m2setvel;m3setvel;m1pos;m2pos;m3pos;m1cur;m2cur;m3cur;ypos;ang;\n";
  double t = 0;
  for (int k = 0; k < rows; ++k) {
    char line[256];
    std::snprintf(line, sizeof line, "%g;%g;%g;%g;%d;%d;%d;0.5;0.25;1;%d;%d;\n", t, k % 2 ? -34.641 : 34.641, k % 2 ? 10.0 : 0.0,
                  k == 5 ? -6e-6 : 20.0, 10 * k, -5 * k, 3 * k, 100 + k, 350 + k);
    s += line;
    t += k == gap_after ? gap_ms : 30;
  }
  return s;
}

const std::string kMapping =
    "delimiter: \";\"\n"
    "header_rows: 3\n"
    "names_row: 3\n"
    "max_gap: {value: 100, unit: ms}\n"
    "time: {column: t, unit: ms}\n"
    "columns:\n"
    "  angle_w1: {column: m1pos, scale: 1.99045e-4}\n"
    "  angle_w2: {column: m2pos, scale: 1.99045e-4}\n"
    "  angle_w3: {column: m3pos, scale: 1.99045e-4}\n"
    "  current_w1: {column: m1cur, unit: A, sign_from: m1setvel}\n"
    "  current_w2: {column: m2cur, unit: mA, scale: 1000, sign_from: m2setvel}\n"
    "  current_w3: {column: m3cur, sign_from: {column: m3setvel, dead_band: 0.01}}\n"
    "  y: {column: ypos, unit: mm, scale: -1.8371639}\n"
    "  phi: {column: ang, unit: deg, offset: 1.5707963267948966}\n";

// `csv` (three header rows, ';') with field `field` (0-based) of data row `row` replaced by `value`.
std::string with_field(const std::string& csv, int row, int field, const std::string& value) {
  std::vector<std::string> lines;
  for (size_t a = 0, b; a < csv.size(); a = b + 1) {
    b = csv.find('\n', a);
    lines.push_back(csv.substr(a, b - a));
  }
  std::string& line = lines[static_cast<size_t>(3 + row)];
  size_t start = 0;
  for (int k = 0; k < field; ++k) start = line.find(';', start) + 1;
  line.replace(start, line.find(';', start) - start, value);
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

}  // namespace

TEST_CASE("fit log io: a ';'-separated log with three header rows, signs from the set speeds, pixels and degrees") {
  const std::string log = write_temp("ok.csv", robotino_log(24)), map = write_temp("ok.yaml", kMapping);
  const omnigen::LogMapping mapping = omnigen::read_mapping(map, robotino());
  CHECK(mapping.format.delimiter == ';');
  CHECK(mapping.format.header_rows == 3);
  CHECK(mapping.format.names_row == 3);
  CHECK(mapping.max_gap == doctest::Approx(0.1));
  const omnigen::FitLog f = omnigen::read_fit_log(log, robotino(), &mapping);
  std::remove(log.c_str());
  std::remove(map.c_str());
  REQUIRE(f.size() == 24);
  for (size_t k = 0; k < 24; ++k) {
    INFO("row " << k);
    CHECK(f.t[k] == doctest::Approx(0.03 * static_cast<double>(k)));
    CHECK(f.at("angle_w1")[k] == doctest::Approx(10.0 * static_cast<double>(k) * 1.99045e-4));
    CHECK(f.at("angle_w2")[k] == doctest::Approx(-5.0 * static_cast<double>(k) * 1.99045e-4));
    // 0.5 A with the sign of +-34.641; 0.25 (mA x scale 1000 = A) with that of 10 or 0: 0 where the set speed is 0.
    CHECK(f.at("current_w1")[k] == (k % 2 ? -0.5 : 0.5));
    CHECK(f.at("current_w2")[k] == doctest::Approx(k % 2 ? 0.25 : 0.0));
    CHECK(f.at("current_w3")[k] == (k == 5 ? 0.0 : 1.0));  // -6e-6 is within the dead band
    CHECK(f.at("y")[k] == doctest::Approx(-(100.0 + static_cast<double>(k)) * 1.8371639e-3));
    CHECK(f.at("phi")[k] == doctest::Approx((350.0 + static_cast<double>(k)) * M_PI / 180 + M_PI / 2));
  }
  // Without the dead band, -6e-6 is negative.
  std::string plain_sign = kMapping;
  plain_sign.replace(plain_sign.find("{column: m3setvel, dead_band: 0.01}"), 35, "m3setvel");
  const std::string log2 = write_temp("ok2.csv", robotino_log(24)), map2 = write_temp("ok2.yaml", plain_sign);
  const omnigen::LogMapping mapping2 = omnigen::read_mapping(map2, robotino());
  const omnigen::FitLog f2 = omnigen::read_fit_log(log2, robotino(), &mapping2);
  std::remove(log2.c_str());
  std::remove(map2.c_str());
  CHECK(f2.at("current_w3")[5] == -1.0);
  CHECK(f2.at("current_w3")[4] == 1.0);
  // names_row defaults to the last header row; max_gap may be a bare number of seconds.
  const std::string m2 = write_temp("defaults.yaml", "delimiter: \";\"\nheader_rows: 2\nmax_gap: 0.25\n");
  const omnigen::LogMapping d = omnigen::read_mapping(m2, robotino());
  std::remove(m2.c_str());
  CHECK(d.format.names_row == 2);
  CHECK(d.max_gap == 0.25);
}

TEST_CASE("fit log io: each bad mapping key names file:line:column, the field and what was expected") {
  const std::string f = kDir;
  CHECK(map_error("d1.yaml", "delimiter: ab\n") ==
        f + "d1.yaml:1:12: error: field 'delimiter': expected one of \",\", \";\", \"|\" or a tab (\"\\t\"), got 'ab'");
  CHECK(map_error("d2.yaml", "delimiter: \"#\"\n") ==
        f + "d2.yaml:1:12: error: field 'delimiter': expected one of \",\", \";\", \"|\" or a tab (\"\\t\"), got '#'");
  CHECK(map_error("d3.yaml", "delimiter: [\";\"]\n") ==
        f + "d3.yaml:1:12: error: field 'delimiter': expected one of \",\", \";\", \"|\" or a tab (\"\\t\"), got 'a list'");
  CHECK(map_error("h1.yaml", "header_rows: 0\n") ==
        f + "h1.yaml:1:14: error: field 'header_rows': expected a whole number from 1 to 1000 (the rows above the data), got '0'");
  CHECK(map_error("h2.yaml", "header_rows: 2.5\n") ==
        f + "h2.yaml:1:14: error: field 'header_rows': expected a whole number from 1 to 1000 (the rows above the data), got '2.5'");
  CHECK(map_error("h3.yaml", "header_rows: three\n") ==
        f + "h3.yaml:1:14: error: field 'header_rows': expected a whole number from 1 to 1000 (the rows above the data), got 'three'");
  // names_row is checked against header_rows whatever the order of the keys.
  CHECK(map_error("n1.yaml", "names_row: 4\nheader_rows: 3\n") ==
        f + "n1.yaml:1:12: error: field 'names_row': expected a whole number from 1 to header_rows (3), got '4'");
  CHECK(map_error("n2.yaml", "names_row: 2\n") == f + "n2.yaml:1:12: error: field 'names_row': expected a whole number from 1 to header_rows (1), got '2'");
  CHECK(map_error("g1.yaml", "max_gap: -0.1\n") ==
        f + "g1.yaml:1:10: error: field 'max_gap': expected a positive time step (a number, or {value: 0.1, unit: s}), got '-0.1'");
  CHECK(map_error("g2.yaml", "max_gap: {value: soon, unit: s}\n") ==
        f + "g2.yaml:1:18: error: field 'max_gap.value': expected a positive time step (a number, or {value: 0.1, unit: s}), got 'soon'");
  CHECK(map_error("g3.yaml", "max_gap: {value: 0.1, unit: m}\n") ==
        f + "g3.yaml:1:29: error: field 'max_gap.unit': expected a unit of time (s, ms, us, ns, min), got 'm'");
  CHECK(map_error("g4.yaml", "max_gap: {valeu: 0.1}\n") == f + "g4.yaml:1:11: error: field 'max_gap.valeu': unknown key (valid keys: value, unit)");
  CHECK(map_error("g5.yaml", "max_gap: {unit: s}\n") == f + "g5.yaml:1:10: error: field 'max_gap': missing required field 'value'");
  CHECK(map_error("g6.yaml", "max_gap: 0\n") ==
        f + "g6.yaml:1:10: error: field 'max_gap': expected a positive time step (a number, or {value: 0.1, unit: s}), got '0'");
  CHECK(map_error("s1.yaml", "columns:\n  current_w1: {column: m1cur, sign_from: [m1setvel]}\n") ==
        f + "s1.yaml:2:42: error: field 'columns.current_w1.sign_from': expected the name of the column whose sign 'current_w1' takes (e.g. a set speed), got a list");
  CHECK(map_error("s2.yaml", "columns:\n  current_w1: {column: m1cur, sign_from: \"\"}\n") ==
        f + "s2.yaml:2:42: error: field 'columns.current_w1.sign_from': expected the name of the column whose sign 'current_w1' takes (e.g. a set speed), got an empty name");
  CHECK(map_error("s4.yaml", "columns:\n  current_w1: {column: m1cur, sign_from: {column: m1setvel, dead_band: -1}}\n") ==
        f + "s4.yaml:2:72: error: field 'columns.current_w1.sign_from.dead_band': expected a number >= 0 (in the units of the sign column), got '-1'");
  CHECK(map_error("s5.yaml", "columns:\n  current_w1: {column: m1cur, sign_from: {column: m1setvel, deadband: 1}}\n") ==
        f + "s5.yaml:2:61: error: field 'columns.current_w1.sign_from.deadband': unknown key (valid keys: column, dead_band)");
  CHECK(map_error("s6.yaml", "columns:\n  current_w1: {column: m1cur, sign_from: {dead_band: 1}}\n") ==
        f + "s6.yaml:2:42: error: field 'columns.current_w1.sign_from': missing required field 'column'");
  CHECK(map_error("s7.yaml", "columns:\n  current_w1: {column: m1cur, sign_from: {column: [a]}}\n") ==
        f + "s7.yaml:2:51: error: field 'columns.current_w1.sign_from.column': expected the name of the column whose sign 'current_w1' takes (e.g. a set speed), got a list");
  // The time has no sign.
  CHECK(map_error("s3.yaml", "time: {column: t, sign_from: x}\n") ==
        f + "s3.yaml:1:19: error: field 'time.sign_from': unknown key (valid keys: column, unit, scale, offset)");
  // A signal the model does not have: robotino's wheels are w1, w2, w3 and its inputs currents.
  CHECK(map_error("c1.yaml", "columns:\n  current_w4: m1cur\n") ==
        f + "c1.yaml:2:3: error: field 'columns.current_w4': model robotino has no signal 'current_w4' (its inputs: current_w1, "
            "current_w2, current_w3; angle_<wheel> and rate_<wheel> for the wheels w1, w2, w3; x, y, phi, v1, v2, omega)");
  CHECK(map_error("c2.yaml", "columns:\n  tau_w1: m1cur\n").find("model robotino has no signal 'tau_w1'") != std::string::npos);
  CHECK(map_error("c3.yaml", "columns:\n  angle_fl: m1pos\n").find("has no signal 'angle_fl'") != std::string::npos);
  // Units come from the one table (runtime/omnigen/units.hpp): ns for ROS stamps, Nm as usually spelt.
  CHECK(map_error("u1.yaml", "time: {column: stamp, unit: ns}\n").empty());
  CHECK(map_error("u2.yaml", "columns:\n  phi: {column: ang, unit: furlong}\n") ==
        f + "u2.yaml:2:28: error: field 'columns.phi.unit': unit 'furlong' is unknown; 'phi' is an angle (e.g. rad)");
  CHECK(omnigen::fitio::unit_factor("Nm", "torque") == 1.0);
  CHECK(omnigen::fitio::unit_factor("mN m", "torque") == doctest::Approx(1e-3).epsilon(1e-15));
  CHECK(omnigen::fitio::unit_factor("ns", "time") == doctest::Approx(1e-9).epsilon(1e-15));
  CHECK_FALSE(omnigen::fitio::unit_factor("rad", "duty"));  // an angle is not a duty cycle
  CHECK(map_error("k1.yaml", "delimeter: \";\"\n") ==
        f + "k1.yaml:1:1: error: field 'delimeter': unknown key (valid keys: time, columns, delimiter, header_rows, names_row, units_row, max_gap, non_increasing_times, missing, fit, description)");
}

TEST_CASE("fit log io: a gap longer than the mapping allows, a negative magnitude, a missing sign column") {
  const std::string f = kDir;
  // Two of three wheel angles (and y, phi without x): the message names the one missing angle.
  std::string two_angles = kMapping;
  two_angles.erase(two_angles.find("  angle_w3:"), std::string("  angle_w3: {column: m3pos, scale: 1.99045e-4}\n").size());
  CHECK(log_error("motion", robotino_log(30), two_angles) ==
        f + "motion.csv:3: error: no motion signals: expected all wheel angles (angle_<wheel>), all wheel rates (rate_<wheel>) "
            "or the pose (x, y, phi): angle_w3 is missing; the log has angle_w1, angle_w2");
  // 30 ms steps, then 250 ms from row 9 (t = 270 ms, line 13) to row 10 (t = 520 ms, line 14).
  CHECK(log_error("gap", robotino_log(30, 9, 250), kMapping) ==
        f + "gap.csv:14:1: error: column 't': time step of 0.25 s since line 13 (t = 0.27 s, now 0.52 s); expected a gap of at most 100 ms (max_gap, " +
            f + "gap.yaml:4:1)");
  // A step within the allowed gap is accepted.
  CHECK(log_error("gap_ok", robotino_log(30, 9, 99), kMapping).empty());
  // A signed value in a column that sign_from treats as a magnitude: line 7 (row 3), m1cur starts at column 27.
  std::string neg = robotino_log(24);
  const std::string row3 = "90;-34.641;10;20;30;-15;9;0.5;";
  REQUIRE(neg.find(row3) != std::string::npos);
  neg.replace(neg.find(row3), row3.size(), "90;-34.641;10;20;30;-15;9;-0.5;");
  CHECK(log_error("negative", neg, kMapping) ==
        f + "negative.csv:7:27: error: column 'm1cur': expected a magnitude >= 0 (the mapping gives 'current_w1' the sign of column 'm1setvel'), got -0.5");
  std::string nosign = kMapping;
  nosign.replace(nosign.find("sign_from: m1setvel"), 19, "sign_from: m1set");
  CHECK(log_error("nosign", robotino_log(24), nosign) ==
        f + "nosign.csv:3: error: missing column 'm1set' (sign_from of 'current_w1') (the header has: t, m1setvel, m2setvel, m3setvel, m1pos, m2pos, m3pos, m1cur, m2cur, m3cur, ypos, ang)");
  // A mapped column that is not there is named with the names row's line (3), not line 1.
  std::string nocol = kMapping;
  nocol.replace(nocol.find("column: m3pos"), 13, "column: m3ps");
  CHECK(log_error("nocol", robotino_log(24), nocol) ==
        f + "nocol.csv:3: error: missing column 'm3ps' (mapped to 'angle_w3') (the header has: t, m1setvel, m2setvel, m3setvel, m1pos, m2pos, m3pos, m1cur, m2cur, m3cur, ypos, ang)");
  // The mapping says three header rows, the file has one.
  std::string one = robotino_log(24);
  one.erase(0, one.find("t;m1setvel"));
  CHECK(log_error("one_header", one, kMapping) ==
        f + "one_header.csv:2:1: error: header row 2 of 3 is '0;34.641;0;20;0;0;0;0.5;0.25;1;100;350;': expected a description or unit row, got numbers (does the file have 3 header rows?)");
  // The file is ';'-separated, the mapping does not say so: one column named with all the names.
  const std::string plain = "time: {column: t, unit: ms}\nheader_rows: 3\n";
  CHECK(log_error("no_delimiter", robotino_log(24), plain) ==
        f + "no_delimiter.csv:3:2: error: the names row is one column holding ';': expected comma-separated names (for a semicolon-separated file, set the delimiter to ';')");
}

TEST_CASE("fit log io: a real Robotino log through docs/fit/robotino_map.yaml") {
  // The log is in the repository (data/real/robotino_tpu/SOURCE.md): a missing file is a failure, not a skip.
  const std::string file = std::string(OMNIGEN_REAL_DATA_DIR) + "/robotino_tpu/datasets/for_research_movement_direction/one_surface_type/gray_surface/exp00.csv";
  REQUIRE_MESSAGE(std::filesystem::exists(file), file << " is missing");
  const omnigen::LogMapping mapping = omnigen::read_mapping(std::string(OMNIGEN_SOURCE_DIR) + "/docs/fit/robotino_map.yaml", robotino());
  const omnigen::FitLog f = omnigen::read_fit_log(file, robotino(), &mapping);
  // Line 8 of the file (row 4):
  // 120.041;0.1;0;0;-34.641;0;34.641;-305;0;303;-28.2743;0;25.4469;1.05128;0;1.07692;...
  REQUIRE(f.size() == 577);
  CHECK(f.t[4] == doctest::Approx(0.120041));
  CHECK(f.at("angle_w1")[4] == doctest::Approx(-305.0 / (314 * 16)).epsilon(1e-5));
  CHECK(f.at("angle_w2")[4] == 0.0);
  CHECK(f.at("angle_w3")[4] == doctest::Approx(303.0 / (314 * 16)).epsilon(1e-5));
  CHECK(f.at("current_w1")[4] == -1.05128);  // set speed -34.641
  CHECK(f.at("current_w2")[4] == 0.0);       // set speed 0
  CHECK(f.at("current_w3")[4] == 1.07692);
  // exp168 line 6: a wheel meant to stand still has the set speed -6.07537e-06: within the dead band, no sign.
  // 58.842;-0.15;0.259808;0;103.923;-103.923;-6.07537e-06;-2;0;-15;0;0;0;0.025641;0.025641;0.025641;...
  const omnigen::FitLog g = omnigen::read_fit_log(file.substr(0, file.size() - 9) + "exp168.csv", robotino(), &mapping);
  CHECK(g.at("current_w1")[2] == 0.025641);
  CHECK(g.at("current_w2")[2] == -0.025641);
  CHECK(g.at("current_w3")[2] == 0.0);
}

TEST_CASE("fit log io: units_row: the mapping's units must match the log's units row") {
  const std::string f = kDir;
  const std::string with_units = kMapping + "units_row: 2\n";
  // kMapping reads t in ms, the currents in A (m1cur) and mA (m2cur, whose units row says A), y in mm (the
  // units row says pix), phi in deg: the first mismatch in the row is reported where the log states its unit.
  const std::string mismatch = log_error("units", robotino_log(24), with_units);
  CHECK(mismatch.find(f + "units.csv:2:") == 0);
  CHECK(mismatch.find("column 'm2cur' is in 'A' (units row 2), but the mapping reads it as 'mA' for 'current_w2' (" + f + "units.yaml:") !=
        std::string::npos);
  // Agreeing units (and a column without a `unit`, or an empty cell in the units row) pass.
  std::string agree = with_units;
  agree.replace(agree.find("unit: mA, scale: 1000, "), std::string("unit: mA, scale: 1000, ").size(), "unit: A, ");
  agree.replace(agree.find("unit: mm, scale: -1.8371639"), std::string("unit: mm, scale: -1.8371639").size(), "scale: -1.8371639e-3");
  CHECK(log_error("units_ok", robotino_log(24), agree).empty());
  std::string log = robotino_log(24);
  const size_t ms = log.find("ms;rad/s");
  REQUIRE(ms != std::string::npos);
  log = log.substr(0, ms) + log.substr(ms + 1);  // "ms" -> "s": the log says t is in s, the mapping in ms
  CHECK(log_error("units_t", log, agree).find("column 't' is in 's' (units row 2), but the mapping reads it as 'ms' for 't'") != std::string::npos);
  // The key itself.
  CHECK(map_error("units_row_range.yaml", "delimiter: \";\"\nheader_rows: 3\nunits_row: 4\n") ==
        f + "units_row_range.yaml:3:12: error: field 'units_row': expected a whole number from 1 to header_rows (3), got '4'");
  CHECK(map_error("units_row_names.yaml", "header_rows: 3\nnames_row: 3\nunits_row: 3\n") ==
        f + "units_row_names.yaml:3:12: error: field 'units_row': the units row cannot be the names row (3)");
}

TEST_CASE("fit log io: non_increasing_times: error (default) refuses the log, drop drops and counts the rows") {
  const std::string f = kDir;
  // 30 rows every 30 ms; row 10 repeats row 9's time (270 ms), row 11 goes back to 260 ms: both are not above
  // the last kept time (270 ms), so both are dropped; row 12 (360 ms) is kept.
  std::string dup = with_field(with_field(robotino_log(30), 10, 0, "270"), 11, 0, "260");
  CHECK(log_error("dup", dup, kMapping) == f + "dup.csv:14:1: error: column 't': duplicate time 270 (also on line 13); expected strictly increasing times");
  CHECK(log_error("dup_error", dup, kMapping + "non_increasing_times: error\n") ==
        f + "dup_error.csv:14:1: error: column 't': duplicate time 270 (also on line 13); expected strictly increasing times");
  const std::string log = write_temp("drop.csv", dup), map = write_temp("drop.yaml", kMapping + "non_increasing_times: drop\n");
  const omnigen::LogMapping mapping = omnigen::read_mapping(map, robotino());
  const omnigen::FitLog d = omnigen::read_fit_log(log, robotino(), &mapping);
  std::remove(log.c_str());
  std::remove(map.c_str());
  CHECK(d.dropped_rows == 2);
  REQUIRE(d.size() == 28);
  for (size_t k = 0; k < 28; ++k) {
    const double row = static_cast<double>(k < 10 ? k : k + 2);  // the raw row each kept sample comes from
    INFO("sample " << k);
    CHECK(d.t[k] == doctest::Approx(0.03 * row));
    CHECK(d.at("angle_w1")[k] == doctest::Approx(10.0 * row * 1.99045e-4));
  }
  // Dropping can leave a gap the mapping does not allow: 270 ms to 360 ms is 90 ms (< 100 ms here), fine; a
  // clean log has nothing dropped.
  const std::string clean = write_temp("clean.csv", robotino_log(30));
  CHECK(omnigen::read_fit_log(clean, robotino(), &mapping).dropped_rows == 0);
  std::remove(clean.c_str());
}

TEST_CASE("fit log io: missing_when on a column and a rule over several columns mark samples missing, not zero") {
  // ang (field 11) reads 0 on rows 4 and 5; ypos (field 10) and ang both read 0 on row 7.
  std::string csv = with_field(with_field(robotino_log(30), 4, 11, "0"), 5, 11, "0");
  csv = with_field(with_field(csv, 7, 10, "0"), 7, 11, "0");
  std::string per_column = kMapping;
  per_column.replace(per_column.find("offset: 1.5707963267948966}"), 27, "offset: 1.5707963267948966, missing_when: 0}");
  {
    const std::string log = write_temp("mw.csv", csv), map = write_temp("mw.yaml", per_column);
    const omnigen::LogMapping mapping = omnigen::read_mapping(map, robotino());
    const omnigen::FitLog d = omnigen::read_fit_log(log, robotino(), &mapping);
    std::remove(log.c_str());
    std::remove(map.c_str());
    CHECK(d.missing_count("phi") == 3);  // rows 4, 5, 7
    for (size_t k = 0; k < d.size(); ++k) CHECK(d.is_missing("phi", k) == (k == 4 || k == 5 || k == 7));
    CHECK(d.missing_count("y") == 0);  // y's own zero on row 7 is a reading (no rule for y)
    CHECK(!d.missing.count("angle_w1"));
    CHECK(d.at("y")[7] == 0.0);
  }
  {
    // The rule: where ypos and ang are both 0 (row 7 only), y and phi (read from them) have no reading.
    const std::string log = write_temp("rule.csv", csv), map = write_temp("rule.yaml", kMapping + "missing: [{columns: [ypos, ang], when: 0}]\n");
    const omnigen::LogMapping mapping = omnigen::read_mapping(map, robotino());
    const omnigen::FitLog d = omnigen::read_fit_log(log, robotino(), &mapping);
    std::remove(log.c_str());
    std::remove(map.c_str());
    CHECK(d.missing_count("phi") == 1);
    CHECK(d.missing_count("y") == 1);
    CHECK(d.is_missing("phi", 7));
    CHECK(d.is_missing("y", 7));
    CHECK(!d.is_missing("phi", 4));
  }
  {
    // With rows dropped first, the masks follow the kept rows: rows 10, 11 dropped, raw row 20 is sample 18.
    std::string dirty = with_field(with_field(robotino_log(30), 10, 0, "270"), 11, 0, "260");
    dirty = with_field(with_field(dirty, 20, 10, "0"), 20, 11, "0");
    const std::string log = write_temp("both.csv", dirty),
                      map = write_temp("both.yaml", kMapping + "non_increasing_times: drop\nmissing: [{columns: [ypos, ang], when: 0}]\n");
    const omnigen::LogMapping mapping = omnigen::read_mapping(map, robotino());
    const omnigen::FitLog d = omnigen::read_fit_log(log, robotino(), &mapping);
    std::remove(log.c_str());
    std::remove(map.c_str());
    CHECK(d.dropped_rows == 2);
    CHECK(d.missing_count("phi") == 1);
    CHECK(d.is_missing("phi", 18));
  }
  // A rule's column that is not in the log.
  CHECK(log_error("rule_nocol", csv, kMapping + "missing: [{columns: [ang, ax], when: 0}]\n") ==
        kDir + "rule_nocol.csv:3: error: missing column 'ax' (a column of a 'missing' rule) (the header has: t, m1setvel, m2setvel, m3setvel, m1pos, m2pos, m3pos, m1cur, m2cur, m3cur, ypos, ang)");
}

TEST_CASE("fit log io: each bad non_increasing_times, missing_when and missing rule names file:line:column") {
  const std::string f = kDir;
  CHECK(map_error("nit.yaml", "non_increasing_times: keep\n") ==
        f + "nit.yaml:1:23: error: field 'non_increasing_times': expected 'error' (refuse the log) or 'drop' (drop each row whose time is not above the last kept one), got 'keep'");
  CHECK(map_error("mw1.yaml", "columns:\n  phi: {column: ang, missing_when: none}\n") ==
        f + "mw1.yaml:2:36: error: field 'columns.phi.missing_when': expected the raw value that means no reading (a number, e.g. 0), got 'none'");
  CHECK(map_error("mw2.yaml", "columns:\n  current_w1: {column: m1cur, missing_when: 0}\n") ==
        f + "mw2.yaml:2:45: error: field 'columns.current_w1.missing_when': 'current_w1' is an input, and the simulation needs every input at every step; expected missing_when only on measured signals");
  CHECK(map_error("mw3.yaml", "time: {column: t, missing_when: 0}\n") ==
        f + "mw3.yaml:1:19: error: field 'time.missing_when': unknown key (valid keys: column, unit, scale, offset)");
  CHECK(map_error("r1.yaml", "missing: {columns: [a]}\n") == f + "r1.yaml:1:10: error: field 'missing': expected a list of rules {columns: [c1, c2, ...], when: 0}");
  CHECK(map_error("r2.yaml", "missing:\n  - {columns: [ang], whenn: 0}\n") == f + "r2.yaml:2:22: error: field 'missing[0].whenn': unknown key (valid keys: columns, when)");
  CHECK(map_error("r3.yaml", "missing:\n  - {columns: [ang]}\n") == f + "r3.yaml:2:5: error: field 'missing[0]': missing required field 'when'");
  CHECK(map_error("r4.yaml", "missing:\n  - {columns: [], when: 0}\n") == f + "r4.yaml:2:15: error: field 'missing[0].columns': expected a non-empty list of log column names");
  CHECK(map_error("r5.yaml", "missing:\n  - {columns: [ang], when: zero}\n") ==
        f + "r5.yaml:2:28: error: field 'missing[0].when': expected the raw value that means no reading (a number, e.g. 0), got 'zero'");
  CHECK(map_error("r6.yaml", "missing:\n  - [ang]\n") == f + "r6.yaml:2:5: error: field 'missing[0]': expected {columns: [c1, c2, ...], when: 0}");
  CHECK(map_error("r7.yaml", "columns:\n  phi: {column: ang}\nmissing:\n  - {columns: [ax, ay], when: 0}\n") ==
        f + "r7.yaml:4:5: error: field 'missing[0]': none of its columns is mapped to a signal under 'columns'; expected at least one (the rule would mark nothing)");
  CHECK(map_error("r8.yaml", "columns:\n  current_w1: {column: m1cur}\nmissing:\n  - {columns: [m1cur], when: 0}\n") ==
        f + "r8.yaml:4:5: error: field 'missing[0]': column 'm1cur' is read for the input 'current_w1', and the simulation needs every input at every step; expected columns of measured signals only");
}
