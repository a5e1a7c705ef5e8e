// The bad-log catalogue at the CSV reader level (issue 8), beyond tests/runtime/test_csv.cpp: each case a file
// as a user would have it and the exact message, file:line[:column] and the expected form. Plus the big-log
// case: CsvReader streams (its own test, in a fresh process, because it measures the peak memory).
#include <doctest/doctest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <omnigen/csv.hpp>
#include <omnigen/input_series.hpp>

#include <cstdio>
#include <fstream>
#include <string>

namespace {

// Per process: two test runs (e.g. CI's two build folders, or parallel ctest) must not share a file.
const std::string kDir = "/tmp/omnigen_test_csvcat_" + std::to_string(::getpid()) + "_";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = kDir + name + ".csv";
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// What omnisim simulate --input-csv does with a log: the table, strictly increasing t, every column an input.
std::string error_of(const std::string& name, const std::string& text) {
  const std::string path = write_temp(name, text);
  std::string what;
  try {
    const omnigen::CsvTable t = omnigen::read_csv(path);
    omnigen::InputSeries series(t, {"tau_fl", "tau_fr"}, {0, 0}, omnigen::Hold::zero_order);
  } catch (const omnigen::UserError& e) {
    what = e.what();
  }
  std::remove(path.c_str());
  return what;
}

// AddressSanitizer keeps freed memory in quarantine, so peak memory says nothing about the reader there.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kMeasureMemory = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kMeasureMemory = false;
#else
constexpr bool kMeasureMemory = true;
#endif
#else
constexpr bool kMeasureMemory = true;
#endif

long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

}  // namespace

TEST_CASE("csv catalogue: each bad log names file:line:column and the expected form") {
  const std::string f = kDir;
  // Missing header: the first row is data.
  CHECK(error_of("noheader", "0,0.1,0.2\n1,0.1,0.2\n") ==
        f + "noheader.csv:1:1: error: the first row is '0,0.1,0.2': expected a header row of column names (e.g. t,tau_fl,...), got a number");
  // Unknown column: a misspelt input is named with its place in the header.
  CHECK(error_of("unknown", "t,tau_fl,tau_rf\n0,1,2\n1,1,2\n") ==
        f + "unknown.csv:1:10: error: unknown column 'tau_rf' (expected t and inputs among: tau_fl, tau_fr)");
  CHECK(error_of("unknown_after_comment", "# exported by logger 2.1\n t , tau_x\n0,1\n1,1\n") ==
        f + "unknown_after_comment.csv:2:6: error: unknown column 'tau_x' (expected t and inputs among: tau_fl, tau_fr)");
  // No time column.
  CHECK(error_of("notime", "time,tau_fl\n0,1\n1,1\n") == f + "notime.csv:1: error: missing column 't' (the header has: time, tau_fl)");
  // Empty file, a file with only a BOM, only comments and blank lines.
  CHECK(error_of("empty", "") == f + "empty.csv:1:1: error: the file is empty; expected a header row of column names (e.g. t,tau_fl,...)");
  CHECK(error_of("bom_only", "\xEF\xBB\xBF") == f + "bom_only.csv:1:1: error: the file is empty; expected a header row of column names (e.g. t,tau_fl,...)");
  CHECK(error_of("comments_only", "# nothing logged\n\n  \n") ==
        f + "comments_only.csv:1:1: error: the file is empty; expected a header row of column names (e.g. t,tau_fl,...)");
  // A header and no rows; one row.
  CHECK(error_of("header_only", "t,tau_fl\n") == f + "header_only.csv:1: error: expected at least 2 data rows, got 0");
  CHECK(error_of("one_row", "t,tau_fl\n0,1\n") == f + "one_row.csv:2: error: expected at least 2 data rows, got 1");
  // Text, a decimal comma, an empty field, out of range, NaN, inf in a number field.
  CHECK(error_of("text", "t,tau_fl\n0,1\n0.5,high\n") == f + "text.csv:3:5: error: column 'tau_fl': expected a number, got 'high'");
  CHECK(error_of("decimal_comma", "t,tau_fl\n0,1\n0,5,2\n") ==
        f + "decimal_comma.csv:3:5: error: expected 2 comma-separated fields (as in the header), got 3");
  CHECK(error_of("empty_field", "t,tau_fl\n0,\n1,1\n") == f + "empty_field.csv:2:3: error: column 'tau_fl': expected a number, got ''");
  CHECK(error_of("overflow", "t,tau_fl\n0,1e999\n1,1\n") == f + "overflow.csv:2:3: error: column 'tau_fl': expected a number within the range of a double, got '1e999'");
  CHECK(error_of("nan", "t,tau_fl\n0,NaN\n1,1\n") == f + "nan.csv:2:3: error: column 'tau_fl': expected a finite number, got 'NaN'");
  CHECK(error_of("inf", "t,tau_fl\n0,1\ninf,1\n") == f + "inf.csv:3:1: error: column 't': expected a finite number, got 'inf'");
  // Times not increasing, duplicate times.
  CHECK(error_of("backwards", "t,tau_fl\n0,1\n1,1\n0.5,1\n") ==
        f + "backwards.csv:4:1: error: column 't': time 0.5 is before the previous row's 1; expected strictly increasing times");
  CHECK(error_of("duplicate", "t,tau_fl\n0,1\n0.1,1\n0.1,2\n") ==
        f + "duplicate.csv:4:1: error: column 't': duplicate time 0.1 (also on line 3); expected strictly increasing times");
  // Bare CR line ends (classic Mac) would otherwise read as one long header.
  CHECK(error_of("cr_only", "t,tau_fl\r0,1\r1,1\r") ==
        f + "cr_only.csv:1:9: error: line ends are a bare carriage return (CR); expected LF or CRLF line ends");
}

TEST_CASE("csv catalogue: BOM, CRLF, comments, spaces and a missing final newline are accepted") {
  const std::string path = write_temp("accepted", "\xEF\xBB\xBF# log\r\nt , tau_fr\r\n\r\n0, 1.5\r\n# pause\r\n2e-1 ,-2\r\n0.4,+3");
  const omnigen::CsvTable t = omnigen::read_csv(path);
  std::remove(path.c_str());
  REQUIRE(t.names == std::vector<std::string>{"t", "tau_fr"});
  CHECK(t.columns[0] == std::vector<double>{0, 0.2, 0.4});
  CHECK(t.columns[1] == std::vector<double>{1.5, -2, 3});
  CHECK(t.lines == std::vector<long>{4, 6, 7});
  omnigen::InputSeries series(t, {"tau_fl", "tau_fr"}, {7, 0}, omnigen::Hold::zero_order);
  double u[2];
  series.at(0.3, u);
  CHECK(u[0] == 7);  // no column: the fixed value
  CHECK(u[1] == -2);
}

// Its own ctest entry (csv_streaming): the peak-memory figures are only meaningful in a fresh process.
TEST_CASE("csv catalogue big log: CsvReader streams a 64 MB log in a few MB; read_csv holds the table") {
  const std::string path = kDir + "big.csv";
  long bytes = 0, rows = 0;
  {
    std::ofstream out(path, std::ios::binary);
    const std::string head = "t,tau_fl,tau_fr,tau_rl,tau_rr,x,y,phi,v1,v2,omega\n";
    out << head;
    bytes += static_cast<long>(head.size());
    char line[256];
    for (; bytes < 64L << 20; ++rows) {
      const int n = std::snprintf(line, sizeof line, "%.4f,0.125,-0.25,0.5,-1,1.5,2.25,-3.125,0.0625,4,-5\n", rows * 1e-3);
      out.write(line, n);
      bytes += n;
    }
  }
  const long before = peak_rss_kb();
  double sum = 0;
  long seen = 0;
  {
    omnigen::CsvReader reader(path);
    std::vector<double> row;
    while (reader.next(row)) {
      sum += row[1];
      ++seen;
    }
  }
  const long streamed = peak_rss_kb() - before;
  CHECK(seen == rows);
  CHECK(sum == doctest::Approx(0.125 * static_cast<double>(rows)));
  // One line and one row of fields: the peak must not grow with the file (64 MB); 4 MB is allocator slack.
  if (kMeasureMemory) CHECK(streamed < 4 * 1024);
  // The table holds 11 doubles and a line number per row (~ 96 bytes a row): the measurement can see memory.
  const omnigen::CsvTable t = omnigen::read_csv(path);
  const long table = peak_rss_kb() - before;
  std::remove(path.c_str());
  CHECK(t.rows() == static_cast<std::size_t>(rows));
  if (kMeasureMemory) CHECK(table > 88L * rows / 1024);
  MESSAGE("64 MB log, " << rows << " rows: streaming peak +" << streamed << " kB, read_csv peak +" << table << " kB");
}
