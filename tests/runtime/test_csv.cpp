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
  } catch (const omnigen::CsvError& e) {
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
  CHECK(error_of("fields", "t,x\n0,1,2\n") == f + "fields.csv:2: error: expected 2 comma-separated fields (as in the header), got 3");
  CHECK(error_of("onerow", "t,x\n0,1\n") == f + "onerow.csv:2: error: expected at least 2 data rows, got 1");
  CHECK(error_of("back", "t,x\n0,1\n1,1\n0.5,1\n") ==
        f + "back.csv:4: error: column 't': time 0.5 is before the previous row's 1; expected strictly increasing times");
  CHECK(error_of("same", "t,x\n0,1\n1,1\n1,1\n") ==
        f + "same.csv:4: error: column 't': duplicate time 1 (also on line 3); expected strictly increasing times");
  CHECK(error_of("missing", "time,x\n0,1\n1,1\n") == f + "missing.csv:1: error: missing column 't' (the header has: time, x)");
}

TEST_CASE("csv: a file that does not exist") {
  try {
    omnigen::read_csv("/nonexistent/dir/log.csv");
    FAIL("expected an error");
  } catch (const omnigen::CsvError& e) {
    CHECK(std::string(e.what()) == "/nonexistent/dir/log.csv: error: cannot open the file for reading");
  }
}
