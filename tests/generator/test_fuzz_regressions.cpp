// Regression inputs for the readers (issue 8): every file under tests/data/fuzz/spec/ (spec reader) and
// tests/data/fuzz/csv/ (CSV log reader) once crashed, hung, exhausted memory or escaped as an internal error.
// Each must now end in the reader's own error, with the exact message in <file>.expected (FILE stands for the
// path), within a few seconds (ctest TIMEOUT). A file without .expected must be accepted.
#include <doctest/doctest.h>

#include <omnigen/csv.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/controllability.hpp"
#include "spec/spec.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> inputs(const std::string& kind) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(OMNIGEN_SOURCE_DIR) / "tests/data/fuzz" / kind))
    if (e.path().extension() != ".expected" && e.path().filename().string()[0] != '.') files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The expected message with FILE replaced by the path; empty when the input must be accepted.
std::string expected(const fs::path& input) {
  std::ifstream in(input.string() + ".expected");
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && s.back() == '\n') s.pop_back();
  for (size_t at; (at = s.find("FILE")) != std::string::npos;) s.replace(at, 4, input.string());
  return s;
}

}  // namespace

TEST_CASE("fuzz regressions: the spec reader ends every input in an UserError") {
  const auto files = inputs("spec");
  CHECK(files.size() >= 8);
  for (const auto& f : files) {
    CAPTURE(f.string());
    std::string got;
    try {
      omnigen::Spec parsed = omnigen::parse_spec_file(f.string());
      omnigen::check_controllable(parsed, true);  // as `omnigen derive --allow-uncontrollable`
    } catch (const omnigen::UserError& e) {
      got = e.what();
    }
    CHECK(got == expected(f));
  }
}

TEST_CASE("fuzz regressions: the CSV reader ends every input in a UserError") {
  for (const auto& f : inputs("csv")) {
    CAPTURE(f.string());
    std::string got;
    try {
      const omnigen::CsvTable t = omnigen::read_csv(f.string());
      if (t.has("t")) omnigen::require_increasing(t, "t");
    } catch (const omnigen::UserError& e) {
      got = e.what();
    }
    CHECK(got == expected(f));
  }
}
