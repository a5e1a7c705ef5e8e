// process.hpp: programs start from an argument vector (no shell sees any word), output goes where asked, and
// $CXX-style commands split into words by the documented rule.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "process.hpp"

namespace fs = std::filesystem;
using omnigen::process::command_words;
using omnigen::process::run;

namespace {

struct Scratch {
  fs::path dir;
  Scratch() {
    std::string t = (fs::temp_directory_path() / "omnigen-process-XXXXXX").string();
    REQUIRE(mkdtemp(t.data()) != nullptr);
    dir = t;
  }
  ~Scratch() { fs::remove_all(dir); }
  std::string read(const std::string& name) const {
    std::ifstream in(dir / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
};

}  // namespace

TEST_CASE("process::run hands every word to the program as it is") {
  Scratch s;
  const std::string log = (s.dir / "log").string();
  // Words a shell would act on: quotes, ;, $(...), backquotes, a newline, a glob, a redirection.
  const std::vector<std::string> words = {"a b", "'\";", "$(touch " + (s.dir / "x").string() + ")",
                                          "`touch " + (s.dir / "y").string() + "`", "line\nfeed", "*", "> z"};
  std::vector<std::string> argv = {"printf", "[%s]"};
  argv.insert(argv.end(), words.begin(), words.end());
  CHECK(run(argv, log) == 0);
  std::string expected;
  for (const auto& w : words) expected += "[" + w + "]";
  CHECK(s.read("log") == expected);
  CHECK_FALSE(fs::exists(s.dir / "x"));
  CHECK_FALSE(fs::exists(s.dir / "y"));
  CHECK_FALSE(fs::exists(fs::current_path() / "z"));
}

TEST_CASE("process::run: exit status, signals, stderr into the log, stdin empty, a missing program") {
  Scratch s;
  const std::string log = (s.dir / "log").string();
  CHECK(run({"sh", "-c", "echo out; echo err >&2; exit 3"}, log) == 3);
  CHECK(s.read("log") == "out\nerr\n");
  CHECK(run({"sh", "-c", "kill -9 $$"}, log) == 128 + 9);
  CHECK(run({"cat"}, log) == 0);  // stdin is /dev/null: cat ends at once
  CHECK(s.read("log").empty());
  CHECK(run({"omnigen-no-such-program"}, log) == 127);
  CHECK(s.read("log").find("cannot start 'omnigen-no-such-program'") != std::string::npos);
  CHECK_THROWS_AS(run({}, log), std::invalid_argument);
  CHECK_THROWS_AS(run({"true"}, (s.dir / "no" / "log").string()), std::runtime_error);
}

TEST_CASE("process::command_words: spaces and tabs separate, quotes group, nothing else is special") {
  using V = std::vector<std::string>;
  CHECK(command_words("ccache g++") == V{"ccache", "g++"});
  CHECK(command_words("  g++\t-O2  ") == V{"g++", "-O2"});
  CHECK(command_words("\"/opt/my tools/g++\" -O2") == V{"/opt/my tools/g++", "-O2"});
  CHECK(command_words("'it''s' x\"y z\"") == V{"its", "xy z"});
  CHECK(command_words("a;b $(c) `d` \\e ~ * |") == V{"a;b", "$(c)", "`d`", "\\e", "~", "*", "|"});
  CHECK(command_words("").empty());
  CHECK(command_words(" \t ").empty());
  CHECK_THROWS_AS(command_words("\"g++"), std::invalid_argument);
  CHECK_THROWS_AS(command_words("g++ 'x"), std::invalid_argument);
  CHECK(omnigen::process::shown({"g++", "-I/a b", "it's"}) == "g++ '-I/a b' 'it'\\''s'");
}
