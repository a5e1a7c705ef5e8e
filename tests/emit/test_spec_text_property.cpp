// A spec is data (issue 19, docs/security.md): over every spec of the fuzz corpus (the seeds scripts/fuzz uses:
// specs/, tests/data/, examples/ekf/, and tests/data/fuzz/spec/, which holds texts crafted to break out of
// comments and string literals), each one the reader accepts gives a header that compiles (-fsyntax-only,
// warning-free) and whose code, with comments and string literals removed, holds none of the spec's free texts
// of at least 8 characters with a character outside [A-Za-z0-9_], nor any such line of one (shorter or
// identifier-like texts such as "m0" or "kg" legitimately appear as names).
#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"
#include "analysis/controllability.hpp"
#include "spec/spec.hpp"

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The code of a C++ file with every comment and string or character literal replaced by one space. Splices
// (backslash-newline) continue a // comment, as they do for the compiler.
std::string code_only(const std::string& h) {
  std::string out;
  size_t i = 0;
  while (i < h.size()) {
    if (h.compare(i, 2, "//") == 0) {
      while (i < h.size() && h[i] != '\n') i += (h[i] == '\\' && i + 1 < h.size() && h[i + 1] == '\n') ? 2 : 1;
      out += ' ';
    } else if (h.compare(i, 2, "/*") == 0) {
      const size_t end = h.find("*/", i + 2);
      i = end == std::string::npos ? h.size() : end + 2;
      out += ' ';
    } else if (h[i] == '"' || h[i] == '\'') {
      const char q = h[i++];
      while (i < h.size() && h[i] != q && h[i] != '\n') i += h[i] == '\\' ? 2 : 1;
      ++i;
      out += ' ';
    } else {
      out += h[i++];
    }
  }
  return out;
}

// Free texts of a spec: the values of its text fields and every mapping key.
void free_texts(const YAML::Node& n, std::set<std::string>& out) {
  static const std::set<std::string> text_fields = {"description", "unit", "name", "type", "side", "orientation"};
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      out.insert(it->first.Scalar());
      if (text_fields.count(it->first.Scalar()) && it->second.IsScalar()) out.insert(it->second.Scalar());
      free_texts(it->second, out);
    }
  } else if (n.IsSequence()) {
    for (const auto& e : n) free_texts(e, out);
  }
}

bool checkable(const std::string& s) {
  return s.size() >= 8 && std::any_of(s.begin(), s.end(), [](char c) {
           return !(std::isalnum(static_cast<unsigned char>(c)) || c == '_');
         });
}

std::vector<fs::path> corpus() {
  const fs::path root = OMNIGEN_SOURCE_DIR;
  std::vector<fs::path> files;
  for (const char* dir : {"specs", "tests/data", "examples/ekf", "tests/data/fuzz/spec"})
    for (const auto& e : fs::directory_iterator(root / dir))
      if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("property: spec text never becomes code in the emitted header") {
  std::string tmpl = (fs::temp_directory_path() / "omnigen-property-XXXXXX").string();
  REQUIRE(mkdtemp(tmpl.data()) != nullptr);
  const fs::path dir = tmpl;
  int accepted = 0, rejected = 0, checked_texts = 0;
  for (const auto& spec : corpus()) {
    CAPTURE(spec.string());
    try {
      omnigen::Spec parsed = omnigen::parse_spec_file(spec.string());
      omnigen::check_controllable(parsed, true);  // as `omnigen derive --allow-uncontrollable`
    } catch (const omnigen::UserError&) {
      ++rejected;
      continue;
    }
    ++accepted;
    const fs::path out = dir / spec.stem();
    const std::string log = (dir / "log").string();
    REQUIRE(omnigen::process::run({OMNIGEN_BINARY, "derive", spec.string(), "-o", out.string(), "--allow-uncontrollable"}, log) == 0);
    fs::path header;
    for (const auto& e : fs::directory_iterator(out)) header = e.path();
    REQUIRE(!header.empty());
    const int cc = omnigen::process::run({OMNIGEN_TEST_CXX, "-std=c++17", "-fsyntax-only", "-Wall", "-Wextra", "-Wpedantic", "-Werror",
                                          "-x", "c++", header.string()}, log);
    CHECK_MESSAGE(cc == 0, read(log));
    const std::string code = code_only(read(header));
    std::set<std::string> texts;
    free_texts(YAML::LoadFile(spec.string()), texts);
    // Each line of a text counts on its own too: a text that left its comment line by line is found.
    for (const std::string& whole : std::set<std::string>(texts)) {
      std::string line;
      for (char c : whole + "\n")
        if (c == '\n' || c == '\r') texts.insert(line), line.clear();
        else line += c;
    }
    for (const auto& t : texts) {
      if (!checkable(t)) continue;
      ++checked_texts;
      CAPTURE(t);
      CHECK(code.find(t) == std::string::npos);
    }
  }
  fs::remove_all(dir);
  MESSAGE("specs accepted: " << accepted << ", refused: " << rejected << ", free texts checked: " << checked_texts);
  // Not vacuous: the corpus holds accepted specs with long free texts, and crafted ones that are refused.
  CHECK(accepted >= 15);
  CHECK(rejected >= 8);
  CHECK(checked_texts >= 40);
}

TEST_CASE("property check itself: code_only keeps code and drops comments and literals") {
  CHECK(code_only("int a; // x */ y\nint b; /* c\n d */ int e = \"s\\\" t\"; char f = '\\'';") ==
        "int a;  \nint b;   int e =  ; char f =  ;");
  CHECK(code_only("// spliced \\\nstill comment\ncode") == " \ncode");
}
