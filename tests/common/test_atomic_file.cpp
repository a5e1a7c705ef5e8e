// omnigen/atomic_file.hpp: an output is the whole content or nothing. A write that fails (the target is a folder,
// its folder does not exist) or is abandoned (an exception before the commit) leaves the target as it was and no
// temporary beside it; the message names the target.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "omnigen/atomic_file.hpp"

namespace fs = std::filesystem;
using omnigen::AtomicFile;
using omnigen::write_file_atomically;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "omnigen-atomic-XXXXXX").string();
    REQUIRE(mkdtemp(t.data()) != nullptr);
    path = t;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The folder's entries, sorted by name, separated by spaces.
std::string listing(const fs::path& dir) {
  std::string out;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  for (const auto& n : names) out += n + " ";
  return out;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("write_file_atomically: the content, and nothing else in the folder") {
  TempDir d;
  const std::string content = std::string("line 1\n") + std::string(1 << 20, 'x') + std::string("\0end", 4);  // binary, 1 MB
  write_file_atomically(d.path / "out.txt", content);
  CHECK(read(d.path / "out.txt") == content);
  CHECK(listing(d.path) == "out.txt ");
  write_file_atomically(d.path / "out.txt", "replaced");  // over an existing file
  CHECK(read(d.path / "out.txt") == "replaced");
  CHECK(listing(d.path) == "out.txt ");
}

TEST_CASE("a target that is a folder: an error naming it with the reason, no temporary left") {
  TempDir d;
  fs::create_directory(d.path / "taken");
  const std::string target = (d.path / "taken").string();
  const std::string e = error_of([&] { write_file_atomically(target, "x"); });
  CHECK(e.rfind("cannot write '" + target + "': ", 0) == 0);
  CHECK(e.size() > ("cannot write '" + target + "': ").size());  // the reason follows
  CHECK(listing(d.path) == "taken ");
  CHECK(fs::is_directory(target));
}

TEST_CASE("a folder that does not exist: an error naming the target, nothing written") {
  TempDir d;
  const std::string target = (d.path / "missing" / "out.txt").string();
  CHECK(error_of([&] { write_file_atomically(target, "x"); }) == "cannot write '" + target + "'");
  CHECK(listing(d.path).empty());
}

TEST_CASE("abandoned before the commit: the old content stays, the temporary goes") {
  TempDir d;
  const fs::path target = d.path / "run.csv";
  write_file_atomically(target, "old\n");
  {
    AtomicFile f(target);
    f.stream() << "half of the new rows";
    CHECK(f.temporary() == fs::path(target.string() + ".tmp." + std::to_string(::getpid())));
    CHECK(fs::exists(f.temporary()));
    CHECK(read(target) == "old\n");  // nothing reaches the target before the commit
  }
  CHECK(read(target) == "old\n");
  CHECK(listing(d.path) == "run.csv ");
  // Closed (readable in full, e.g. for a figure) but not committed: the same.
  {
    AtomicFile f(target);
    f.stream() << "rows\n";
    f.close();
    CHECK(read(f.temporary()) == "rows\n");
  }
  CHECK(read(target) == "old\n");
  CHECK(listing(d.path) == "run.csv ");
}
