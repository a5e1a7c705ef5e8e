// libFuzzer target for the spec reader (generator/spec): any bytes go to parse_spec_string as a YAML spec.
// A bad spec must end in omnigen::UserError (the CLI's exit status 2); any other exception, a crash, a
// sanitizer report, a hang or a blow-up of memory is a bug. Uncontrollable layouts are allowed (as in `check`),
// so the controllability analysis
// (analysis/controllability.hpp, the stage after the reader) runs too.
#include <cstddef>
#include <cstdint>
#include <string>

#include "analysis/controllability.hpp"
#include "spec/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    omnigen::Spec spec = omnigen::parse_spec_string(text, "fuzz.yaml");
    omnigen::check_controllable(spec, true);
  } catch (const omnigen::UserError&) {
  }
  return 0;
}
