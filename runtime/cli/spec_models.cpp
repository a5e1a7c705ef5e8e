// Models given by spec path: `omnigen derive` writes the header, the system compiler builds it into a shared
// library with the plugin table (omnigen/plugin.hpp), and the library is cached under
//     $OMNIGEN_CACHE_DIR, else $XDG_CACHE_HOME/omnigen, else ~/.cache/omnigen
// in a folder named by a hash of the spec's content, the formalism, the generator version and the omnigen
// binary, so the second run loads it at once. An entry is trusted only if its stamp matches the key and the
// library loads and reports that key; anything else is rebuilt. Entries appear by rename: complete or absent.
#include <dlfcn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "models.hpp"
#include "omnigen/plugin.hpp"

namespace fs = std::filesystem;

namespace omnisim {

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string hex_fnv1a64(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : s) h = (h ^ ch) * 1099511628211ull;
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

fs::path self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

// The first existing path of the candidates; `what` names it in the error.
fs::path first_existing(const std::vector<fs::path>& candidates, const std::string& what, const std::string& env) {
  for (const auto& c : candidates)
    if (!c.empty() && fs::exists(c)) return c;
  throw std::runtime_error("cannot find " + what + " (set " + env + ")");
}

fs::path omnigen_binary() {
  const char* env = std::getenv("OMNIGEN");
  if (env && *env) return env;
  return first_existing({self_dir() / "omnigen", self_dir() / ".." / "generator" / "omnigen"}, "the omnigen program", "OMNIGEN");
}

fs::path runtime_include_dir() {
  const char* env = std::getenv("OMNIGEN_INCLUDE_DIR");
  if (env && *env) return env;
  return first_existing({self_dir() / ".." / "include", fs::path(OMNISIM_RUNTIME_INCLUDE)}, "the omnigen runtime headers",
                        "OMNIGEN_INCLUDE_DIR")
      .lexically_normal();
}

fs::path cache_root() {
  if (const char* d = std::getenv("OMNIGEN_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return fs::path(d) / "omnigen";
  if (const char* d = std::getenv("HOME"); d && *d) return fs::path(d) / ".cache" / "omnigen";
  return fs::temp_directory_path() / "omnigen-cache";
}

// Runs a shell command with stdout and stderr into `log`; returns the exit status.
int run(const std::string& command, const fs::path& log) {
  const int status = std::system((command + " > " + shell_quote(log.string()) + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// The loaded table of the library at `so`, or null (with the reason in `why`) if it does not load or was built
// for another key. Every build has its own file name: a library, once loaded, may stay loaded (GNU unique symbols)
// and would be returned again for the same path.
const omnigen_plugin* open_plugin(const fs::path& so, const std::string& key, std::string& why) {
  void* handle = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* e = dlerror();
    why = e ? e : "dlopen failed";
    return nullptr;
  }
  auto entry = reinterpret_cast<const omnigen_plugin* (*)()>(dlsym(handle, OMNIGEN_PLUGIN_SYMBOL));
  const omnigen_plugin* t = entry ? entry() : nullptr;
  if (!t || t->abi != OMNIGEN_PLUGIN_ABI || !t->key || key != t->key) {
    why = !t ? "no " OMNIGEN_PLUGIN_SYMBOL " table" : "built for another spec, formalism or generator";
    dlclose(handle);
    return nullptr;
  }
  return t;  // stays loaded for the life of the program
}

std::string tail(const fs::path& log, size_t max_chars) {
  std::string text = read_file(log);
  return text.size() > max_chars ? "..." + text.substr(text.size() - max_chars) : text;
}

// Derives and compiles into `dir` (a fresh folder) the library `so_name`; throws BadInput for a bad spec.
void build_entry(const fs::path& spec, const std::string& formalism, const std::string& key, const std::string& spec_hash,
                 const fs::path& dir, const std::string& so_name) {
  const fs::path log = dir / "derive.log";
  const int derive = run(shell_quote(omnigen_binary().string()) + " derive " + shell_quote(spec.string()) + " -o " +
                             shell_quote((dir / "header").string()) + " --formalism " + formalism,
                         log);
  if (derive != 0) {
    std::string msg = read_file(log);
    while (!msg.empty() && msg.back() == '\n') msg.pop_back();
    if (msg.rfind("omnigen: ", 0) == 0) msg.erase(0, 9);
    if (derive == 2) throw BadInput(msg);
    throw std::runtime_error("omnigen derive failed (status " + std::to_string(derive) + "): " + msg);
  }
  fs::path header;
  for (const auto& e : fs::directory_iterator(dir / "header"))
    if (e.path().extension() == ".hpp") header = e.path();
  // The header must be of the content the key was made from (the spec could change while we work).
  if (read_file(header).find("spec_hash = \"" + spec_hash + "\"") == std::string::npos)
    throw BadInput(spec.string() + ": error: the spec changed while its model was being built; run again");
  const std::string ns = header.stem().string();
  std::string shown = spec.string();
  for (char& ch : shown)
    if (static_cast<unsigned char>(ch) < 0x20) ch = '?';  // the path goes into a // comment
  std::ofstream(dir / "plugin.cpp") << "// omnisim plugin for " << shown << " (" << formalism << ")\n"
                                    << "#include \"" << header.filename().string() << "\"\n"
                                    << "#include \"omnigen/plugin.hpp\"\n"
                                    << "OMNIGEN_PLUGIN(" << ns << ", " << (formalism == "quasi" ? 1 : formalism == "chaplygin" ? 2 : 0) << ", \"" << key
                                    << "\")\n";
  const char* cxx = std::getenv("CXX");
  const std::string compile = std::string(cxx && *cxx ? cxx : "c++") + " -std=c++17 -O2 -fPIC -shared -I" +
                              shell_quote((dir / "header").string()) + " -I" + shell_quote(runtime_include_dir().string()) + " " +
                              shell_quote((dir / "plugin.cpp").string()) + " -o " + shell_quote((dir / so_name).string());
  if (run(compile, dir / "compile.log") != 0)
    throw std::runtime_error("compiling the generated model failed (" + compile + "):\n" + tail(dir / "compile.log", 2000));
  std::ofstream(dir / "stamp") << key << "\n" << so_name;
}

}  // namespace

const omnigen::AnyModel& load_spec_model(const std::string& spec_path, const std::string& formalism) {
  static std::map<std::string, std::unique_ptr<omnigen::AnyModel>> loaded;
  const fs::path spec = fs::absolute(spec_path);
  if (!fs::is_regular_file(spec)) throw BadInput(spec_path + ": error: cannot read the spec (no such file)");
  const fs::path gen = omnigen_binary();
  std::error_code ec;
  const auto gen_size = fs::file_size(gen, ec);
  const auto gen_time = fs::last_write_time(gen, ec).time_since_epoch().count();
  const std::string content = read_file(spec);
  const std::string key = hex_fnv1a64(content + '\0' + formalism + '\0' + OMNIGEN_VERSION + '\0' +
                                      std::to_string(OMNIGEN_PLUGIN_ABI) + '\0' + std::to_string(gen_size) + '\0' +
                                      std::to_string(gen_time));
  if (auto it = loaded.find(key); it != loaded.end()) return *it->second;

  const fs::path root = cache_root(), entry = root / key;
  const omnigen_plugin* table = nullptr;
  std::string why;
  // The stamp names the key and the library file; anything that does not match, load and report the key is rebuilt.
  auto open_entry = [&]() -> const omnigen_plugin* {
    std::istringstream stamp(read_file(entry / "stamp"));
    std::string stamp_key, so_name;
    std::getline(stamp, stamp_key);
    std::getline(stamp, so_name);
    if (stamp_key != key || so_name.empty() || so_name.find('/') != std::string::npos) {
      why = "its stamp does not match";
      return nullptr;
    }
    return open_plugin(entry / so_name, key, why);
  };
  if (fs::exists(entry)) {
    table = open_entry();
    if (!table) {
      std::cerr << "omnisim: cache entry " << entry.string() << " is stale or corrupt (" << why << "); rebuilding it\n";
      fs::remove_all(entry, ec);
      if (ec) throw std::runtime_error("cannot remove the cache entry " + entry.string() + ": " + ec.message());
    }
  }
  if (!table) {
    std::cerr << "omnisim: compiling the model of " << spec_path << " (" << formalism << "; cached in " << entry.string()
              << ")\n";
    fs::create_directories(root, ec);
    if (ec) throw std::runtime_error("cannot create the cache folder " + root.string() + ": " + ec.message());
    std::string tmpl = (root / (key + ".tmp.XXXXXX")).string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a folder in the cache " + root.string());
    const fs::path tmp = tmpl;
    const std::string so_name = "model-" + tmp.extension().string().substr(1) + ".so";  // unique per build
    try {
      build_entry(spec, formalism, key, hex_fnv1a64(content), tmp, so_name);
    } catch (...) {
      fs::remove_all(tmp, ec);
      throw;
    }
    fs::rename(tmp, entry, ec);
    if (ec) {
      fs::remove_all(tmp, ec);
      if (!fs::exists(entry)) throw std::runtime_error("cannot move the built model into the cache: " + ec.message());
      // Another process put the same entry in place first: use theirs.
    }
    table = open_entry();
    if (!table) throw std::runtime_error("the freshly built model in " + entry.string() + " does not load: " + why);
  }
  auto model = std::make_unique<omnigen::AnyModel>(omnigen::any_model_from_plugin(*table, table->name));
  return *loaded.emplace(key, std::move(model)).first->second;
}

}  // namespace omnisim
