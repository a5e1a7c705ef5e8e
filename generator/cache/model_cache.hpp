// Models given by spec path, at run time: the spec is derived in-process (omnigen::generate), the header compiled
// by the system compiler into a shared library exporting the header's model table, and the library cached by the
// spec's content, the formalism and the generator, so the next run loads it at once. What omnisim does with
// `--model path/to/spec.yaml`, for any program linked with omnigen::core.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "generate.hpp"
#include "omnigen/any_model.hpp"

namespace omnigen {

struct ModelCacheOptions {
  std::filesystem::path dir;       // empty: $OMNIGEN_CACHE_DIR, else $XDG_CACHE_HOME/omnigen, else ~/.cache/omnigen
  std::ostream* log = nullptr;     // where "compiling the model of ..." and rebuild notes go (null: std::cerr)
};

// The model of the spec at spec_path, derived with `formalism`: from the cache when an entry of the same spec
// content, formalism and generator is there and loads, else derived, compiled (with $CXX, else c++) and put there
// (entries appear by rename: complete or absent). Loaded once per process; the reference stays valid until exit.
// A spec that cannot be read or derived throws UserError (file:line:column); a compiler failure runtime_error.
const AnyModel& load_spec_model(const std::string& spec_path, Formalism formalism = Formalism::quasi,
                                const ModelCacheOptions& options = {});

// The cache folder load_spec_model uses with these options.
std::filesystem::path model_cache_dir(const ModelCacheOptions& options = {});

}  // namespace omnigen
