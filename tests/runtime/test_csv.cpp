// The CSV reader: what it accepts, and that each malformed file gets an error naming file:line:column.
#include <doctest/doctest.h>

#include <omnigen/csv.hpp>

#include <cstdio>
#include <fstream>
#include <string>

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/omnigen_test_csv_" + name + ".csv";
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string error_of(const std::string& name, const std::string& text) {
  const std::string path = write_temp(name, text);
  try {
    omnigen::CsvTable t = omnigen::read_csv(path);
    omnigen::require_increasing(t, "t");
  } catch (const omnigen::UserError& e) {
    std::remove(path.c_str());
    return e.what();
  }
  std::remove(path.c_str());
  return "";
}

}  // namespace

TEST_CASE("csv: header of names, CRLF, BOM, comments, blanks and spaces are accepted") {
  const std::string path = write_temp("ok", "\xEF\xBB\xBF# a log\r\nt, tau_fl ,x\r\n0,1.5,-2\r\n\r\n0.5, +2e-1 ,3\r\n");
  const omnigen::CsvTable t = omnigen::read_csv(path);
  std::remove(path.c_str());
  REQUIRE(t.names == std::vector<std::string>{"t", "tau_fl", "x"});
  REQUIRE(t.rows() == 2);
  CHECK(t.column("tau_fl")[1] == 0.2);
  CHECK(t.column("x")[0] == -2.0);
  CHECK(t.lines == std::vector<long>{3, 5});
}

TEST_CASE("csv: each malformed file names the place and what was expected") {
  const std::string f = "/tmp/omnigen_test_csv_";
  CHECK(error_of("empty", "") == f + "empty.csv:1:1: error: the file is empty; expected a header row of column names (e.g. t,tau_fl,...)");
  CHECK(error_of("noheader", "0,1\n1,2\n") ==
        f + "noheader.csv:1:1: error: the first row is '0,1': expected a header row of column names (e.g. t,tau_fl,...), got a number");
  CHECK(error_of("dup", "t,x,x\n0,1,2\n") == f + "dup.csv:1:5: error: column 'x' appears twice in the header");
  CHECK(error_of("text", "t,x\n0,1\n1,abc\n") == f + "text.csv:3:3: error: column 'x': expected a number, got 'abc'");
  CHECK(error_of("nan", "t,x\n0,nan\n") == f + "nan.csv:2:3: error: column 'x': expected a finite number, got 'nan'");
  CHECK(error_of("inf", "t,x\n0,1\n1, -inf\n") == f + "inf.csv:3:4: error: column 'x': expected a finite number, got '-inf'");
  CHECK(error_of("fields", "t,x\n0,1,2\n") == f + "fields.csv:2:5: error: expected 2 comma-separated fields (as in the header), got 3");
  CHECK(error_of("short", "t,x\n0\n1,2\n") == f + "short.csv:2:2: error: expected 2 comma-separated fields (as in the header), got 1");
  CHECK(error_of("onerow", "t,x\n0,1\n") == f + "onerow.csv:2: error: expected at least 2 data rows, got 1");
  CHECK(error_of("back", "t,x\n0,1\n1,1\n0.5,1\n") ==
        f + "back.csv:4:1: error: column 't': time 0.5 is before the previous row's 1; expected strictly increasing times");
  CHECK(error_of("same", "t,x\n0,1\n1,1\n1,1\n") ==
        f + "same.csv:4:1: error: column 't': duplicate time 1 (also on line 3); expected strictly increasing times");
  CHECK(error_of("missing", "time,x\n0,1\n1,1\n") == f + "missing.csv:1: error: missing column 't' (the header has: time, x)");
  CHECK(error_of("late", "# log\n\ntime,x\n0,1\n1,1\n") == f + "late.csv:3: error: missing column 't' (the header has: time, x)");
  CHECK(error_of("sign", "t,x\n0,+-1\n") == f + "sign.csv:2:3: error: column 'x': expected a number, got '+-1'");
  CHECK(error_of("range", "t,x\n0,1e400\n") ==
        f + "range.csv:2:3: error: column 'x': expected a number within the range of a double, got '1e400'");
}

TEST_CASE("csv: a file that does not exist") {
  try {
    omnigen::read_csv("/nonexistent/dir/log.csv");
    FAIL("expected an error");
  } catch (const omnigen::UserError& e) {
    CHECK(std::string(e.what()) == "/nonexistent/dir/log.csv: error: cannot open the file for reading");
  }
}

namespace {

std::string format_error_of(const std::string& name, const std::string& text, const omnigen::CsvFormat& format) {
  const std::string path = write_temp(name, text);
  std::string what;
  try {
    omnigen::read_csv(path, format);
  } catch (const omnigen::UserError& e) {
    what = e.what();
  }
  std::remove(path.c_str());
  return what;
}

const omnigen::CsvFormat kRobotino{';', 3, 3};  // ';', description / unit / name rows

}  // namespace

TEST_CASE("csv format: ';', three header rows, the names in the third, a trailing ';' on every line") {
  // As the Festo Robotino logger writes them (data/real/robotino_tpu).
  const std::string path = write_temp("robotino", "Time;1st motor current;Angle;\nms;A;deg;\nt;m1cur;ang;\n"
                                                  "0.0061;0;359;\n28.0666; 0.025641 ;-2.5e1;\n\n58.8858;1.05128;0;\n");
  const omnigen::CsvTable t = omnigen::read_csv(path, kRobotino);
  REQUIRE(t.names == std::vector<std::string>{"t", "m1cur", "ang"});
  CHECK(t.header_line == 3);
  CHECK(t.name_columns == std::vector<long>{1, 3, 9});
  CHECK(t.lines == std::vector<long>{4, 5, 7});
  CHECK(t.column("t") == std::vector<double>{0.0061, 28.0666, 58.8858});
  CHECK(t.column("m1cur") == std::vector<double>{0, 0.025641, 1.05128});
  CHECK(t.column("ang") == std::vector<double>{359, -25, 0});
  // Where a field starts, found again from the row's line: "28.0666; 0.025641 ;-2.5e1;" -> 1, 10, 20.
  CHECK(omnigen::field_column(t, 1, 0) == 1);
  CHECK(omnigen::field_column(t, 1, 1) == 10);
  CHECK(omnigen::field_column(t, 1, 2) == 20);
  CHECK(omnigen::field_column(t, 1, 3) == 0);
  std::remove(path.c_str());
  // A last row without the trailing ';' is accepted too; names in the first of two header rows; tabs, '|'.
  const std::string p2 = write_temp("names_first", "t|x|\ns|m\n0|1|\n1|2\n");
  const omnigen::CsvTable t2 = omnigen::read_csv(p2, {'|', 2, 1});
  std::remove(p2.c_str());
  CHECK(t2.names == std::vector<std::string>{"t", "x"});
  CHECK(t2.column("x") == std::vector<double>{1, 2});
  const std::string p3 = write_temp("tabs", "t\tx\t\n0\t1\t\n");
  const omnigen::CsvTable t3 = omnigen::read_csv(p3, {'\t', 1, 1});
  std::remove(p3.c_str());
  CHECK(t3.column("x") == std::vector<double>{1});
  // The plain format: a names row ending in ',' also marks a trailing ',' on every row.
  const std::string p4 = write_temp("trailing_comma", "t,x,\n0,1,\n1,2\n");
  const omnigen::CsvTable t4 = omnigen::read_csv(p4);
  std::remove(p4.c_str());
  CHECK(t4.names == std::vector<std::string>{"t", "x"});
  CHECK(t4.column("x") == std::vector<double>{1, 2});
}

TEST_CASE("csv format: each malformed file names the place and what was expected") {
  const std::string f = "/tmp/omnigen_test_csv_";
  // The file has one header row where the format says three: the second "header" row is data.
  CHECK(format_error_of("one_header", "t;x;\n0;1;\n1;2;\n2;3;\n", kRobotino) ==
        f + "one_header.csv:2:1: error: header row 2 of 3 is '0;1;': expected a description or unit row, got numbers (does the file have 3 header rows?)");
  // It ends inside the header.
  CHECK(format_error_of("short_header", "Time;Angle;\nms;deg;\n", kRobotino) ==
        f + "short_header.csv:3: error: the file ends after 2 of its 3 header rows; expected the row of column names (row 3) and data rows");
  CHECK(format_error_of("empty", "", kRobotino) ==
        f + "empty.csv:1:1: error: the file is empty; expected a header row of column names (e.g. t,tau_fl,...)");
  // The names row holds a number; an empty name; a name twice.
  CHECK(format_error_of("numeric_names", "Time;Angle;\nms;deg;\nt;0.5;\n0;1;\n", kRobotino) ==
        f + "numeric_names.csv:3:3: error: header row 3 is 't;0.5;': expected the row of column names, got a number");
  CHECK(format_error_of("empty_name", "Time;;Angle;\nms;A;deg;\nt;;ang;\n0;1;2;\n", kRobotino) ==
        f + "empty_name.csv:3:3: error: empty column name in the header row");
  CHECK(format_error_of("twice", "a;b;\nms;deg;\nt;t;\n", kRobotino) == f + "twice.csv:3:3: error: column 't' appears twice in the header");
  // Field counts name the delimiter and the trailing one; a number field is found by its ';'-column.
  CHECK(format_error_of("fields", "Time;Angle;\nms;deg;\nt;ang;\n0;1;\n1;2;3;\n", kRobotino) ==
        f + "fields.csv:5:5: error: expected 2 semicolon-separated fields (as in the header, and a trailing ';'), got 3");
  CHECK(format_error_of("comma_in_semicolon", "Time;Angle;\nms;deg;\nt;ang;\n0;1,5;\n", kRobotino) ==
        f + "comma_in_semicolon.csv:4:3: error: column 'ang': expected a number, got '1,5'");
  CHECK(format_error_of("tab_fields", "t\tx\n0\t1\t2\n", {'\t', 1, 1}) ==
        f + "tab_fields.csv:2:5: error: expected 2 tab-separated fields (as in the header), got 3");
  // Without a trailing delimiter on the names row, an empty last field is still an empty number.
  CHECK(format_error_of("empty_last", "t,x\n0,\n", {}) == f + "empty_last.csv:2:3: error: column 'x': expected a number, got ''");
  // A format that cannot be: a programming error, not a file error.
  CHECK_THROWS_AS(omnigen::CsvReader("/tmp/x.csv", {'.', 1, 1}), std::invalid_argument);
  CHECK_THROWS_AS(omnigen::CsvReader("/tmp/x.csv", {';', 2, 3}), std::invalid_argument);
  CHECK_THROWS_AS(omnigen::CsvReader("/tmp/x.csv", {';', 0, 0}), std::invalid_argument);
}
