// Models given by spec path: generate() derives the header in-process, the system compiler builds it into a
// shared library exporting the header's model table (omnigen/model_table.h), and the library is cached under
//     $OMNIGEN_CACHE_DIR, else $XDG_CACHE_HOME/omnigen, else ~/.cache/omnigen
// in a folder named by a hash of the spec's content, the formalism, the generator (version, table layout and the
// binary that holds it) and the compiler, so the second run loads it at once. An entry is trusted only if its
// stamp matches the key and the library loads and reports that key; anything else is rebuilt. Entries appear by
// rename: complete or absent.
#include "cache/model_cache.hpp"

#include "analysis/controllability.hpp"
#include "emit/model.hpp"
#include "process.hpp"
#include "safe_text.hpp"

#include <dlfcn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace omnigen {

namespace {

const char* const kTableSymbol = "omnigen_model_table";
const char* const kKeySymbol = "omnigen_model_key";

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The program or library this generator is part of (its size and time go into the key: a rebuilt generator may
// emit other code under the same version number).
fs::path generator_binary() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&read_file), &info) && info.dli_fname && *info.dli_fname) {
    std::error_code ec;
    const fs::path p = fs::canonical(info.dli_fname, ec);
    if (!ec) return p;
  }
  std::error_code ec;
  return fs::read_symlink("/proc/self/exe", ec);
}

std::string compiler() {
  const char* cxx = std::getenv("CXX");
  return cxx && *cxx ? cxx : "c++";
}

// Runs a program (an argument vector, no shell) with stdout and stderr into `log`; returns the exit status.
int run(const std::vector<std::string>& argv, const fs::path& log) { return omnigen::process::run(argv, log.string()); }

// The loaded table of the library at `so`, or null (with the reason in `why`) if it does not load or was built
// for another key. Every build has its own file name: a library, once loaded, may stay loaded (GNU unique symbols)
// and would be returned again for the same path.
const ModelTable* open_library(const fs::path& so, const std::string& key, std::string& why) {
  void* handle = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* e = dlerror();
    why = e ? e : "dlopen failed";
    return nullptr;
  }
  auto table_of = reinterpret_cast<const ModelTable* (*)()>(dlsym(handle, kTableSymbol));
  auto key_of = reinterpret_cast<const char* (*)()>(dlsym(handle, kKeySymbol));
  const ModelTable* t = table_of ? table_of() : nullptr;
  const char* k = key_of ? key_of() : nullptr;
  if (!t || !k || key != k || t->version != OMNIGEN_MODEL_TABLE_VERSION) {
    why = !t ? std::string("no ") + kTableSymbol + " table" : "built for another spec, formalism or generator";
    dlclose(handle);
    return nullptr;
  }
  return t;  // stays loaded for the life of the program
}

std::string tail(const fs::path& log, size_t max_chars) {
  std::string text = read_file(log);
  return text.size() > max_chars ? "..." + text.substr(text.size() - max_chars) : text;
}

// Compiles the header `text` of model `ns` into `dir` (a fresh folder) as the library `so_name`.
void build_entry(const std::string& shown_spec, const std::string& formalism, const std::string& key,
                 const std::string& ns, const std::string& text, const fs::path& dir, const std::string& so_name) {
  fs::create_directories(dir / "header");
  std::ofstream(dir / "header" / (ns + ".hpp"), std::ios::binary) << text;
  std::string shown = shown_spec;
  for (char& ch : shown)
    if (static_cast<unsigned char>(ch) < 0x20) ch = '?';  // the path goes into a // comment
  std::ofstream(dir / "model.cpp") << "// omnigen model library for " << shown << " (" << formalism << ")\n"
                                   << "#include \"" << ns << ".hpp\"\n"
                                   << "extern \"C\" const omnigen_model_table_v1* " << kTableSymbol
                                   << "() { return &omnigen::models::" << ns << "::table; }\n"
                                   << "extern \"C\" const char* " << kKeySymbol << "() { return \"" << key << "\"; }\n";
  std::vector<std::string> compile;  // $CXX split into words (process.hpp's rule), e.g. "ccache g++"
  try {
    compile = omnigen::process::command_words(compiler());
  } catch (const std::invalid_argument& e) {
    throw UserError({"CXX", 0, 0}, "", e.what());
  }
  if (compile.empty()) compile = {"c++"};
  compile.insert(compile.end(), {"-std=c++17", "-O2", "-fPIC", "-shared", "-I" + (dir / "header").string(),
                                 (dir / "model.cpp").string(), "-o", (dir / so_name).string()});
  if (run(compile, dir / "compile.log") != 0)
    throw std::runtime_error("compiling the generated model failed (" + omnigen::process::shown(compile) + "):\n" +
                             tail(dir / "compile.log", 2000));
  std::ofstream(dir / "stamp") << key << "\n" << so_name;
}

}  // namespace

fs::path model_cache_dir(const ModelCacheOptions& options) {
  if (!options.dir.empty()) return options.dir;
  if (const char* d = std::getenv("OMNIGEN_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return fs::path(d) / "omnigen";
  if (const char* d = std::getenv("HOME"); d && *d) return fs::path(d) / ".cache" / "omnigen";
  return fs::temp_directory_path() / "omnigen-cache";
}

const AnyModel& load_spec_model(const std::string& spec_path, Formalism formalism, const ModelCacheOptions& options) {
  static std::map<std::string, std::unique_ptr<AnyModel>> loaded;
  std::ostream& log = options.log ? *options.log : std::cerr;
  const std::string fname = formalism_name(formalism);
  const fs::path spec = fs::absolute(spec_path);
  if (!fs::is_regular_file(spec)) throw UserError({spec_path, 0, 0}, "", "cannot read the spec (no such file)");
  const fs::path gen = generator_binary();
  std::error_code ec;
  const auto gen_size = fs::file_size(gen, ec);
  const auto gen_time = fs::last_write_time(gen, ec).time_since_epoch().count();
  const std::string content = read_file(spec);
  const std::string key = emit::content_hash(content + '\0' + fname + '\0' + OMNIGEN_VERSION + '\0' +
                                      std::to_string(OMNIGEN_MODEL_TABLE_VERSION) + '\0' + std::to_string(gen_size) +
                                      '\0' + std::to_string(gen_time) + '\0' + compiler());
  if (auto it = loaded.find(key); it != loaded.end()) return *it->second;

  const fs::path root = fs::absolute(model_cache_dir(options)), entry = root / key;  // absolute: no path reaches a program as an option
  const ModelTable* table = nullptr;
  std::string why;
  // The stamp names the key and the library file; anything that does not match, load and report the key is rebuilt.
  auto open_entry = [&]() -> const ModelTable* {
    std::istringstream stamp(read_file(entry / "stamp"));
    std::string stamp_key, so_name;
    std::getline(stamp, stamp_key);
    std::getline(stamp, so_name);
    if (stamp_key != key || so_name.empty() || so_name.find('/') != std::string::npos) {
      why = "its stamp does not match";
      return nullptr;
    }
    return open_library(entry / so_name, key, why);
  };
  if (fs::exists(entry)) {
    table = open_entry();
    if (!table) {
      log << "omnigen: cache entry " << omnigen::safe_text::for_terminal(entry.string()) << " is stale or corrupt (" << why << "); rebuilding it\n";
      fs::remove_all(entry, ec);
      if (ec) throw std::runtime_error("cannot remove the cache entry " + entry.string() + ": " + ec.message());
    }
  }
  if (!table) {
    // Derived from the very text the key was made from (the file could change while we work).
    Spec parsed = parse_spec_string(content, spec_path);
    check_controllable(parsed, false);
    GenerateOptions gopt;
    gopt.formalism = formalism;
    const Generated g = generate(parsed, gopt);
    log << "omnigen: compiling the model of " << omnigen::safe_text::for_terminal(spec_path) << " (" << fname << "; cached in "
        << omnigen::safe_text::for_terminal(entry.string()) << ")\n";
    fs::create_directories(root, ec);
    if (ec) throw std::runtime_error("cannot create the cache folder " + root.string() + ": " + ec.message());
    std::string tmpl = (root / (key + ".tmp.XXXXXX")).string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a folder in the cache " + root.string());
    const fs::path tmp = tmpl;
    const std::string so_name = "model-" + tmp.extension().string().substr(1) + ".so";  // unique per build
    try {
      build_entry(spec_path, fname, key, g.name, g.header, tmp, so_name);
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
  auto model = std::make_unique<AnyModel>(any_model(*table));
  return *loaded.emplace(key, std::move(model)).first->second;
}

}  // namespace omnigen
