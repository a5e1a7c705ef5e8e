// Finding the model an omnisim command names: a compiled-in model (by spec name and formalism) or a spec path,
// derived, compiled into a shared library and cached (omnigen::load_spec_model, generator/cache/); and building its state from names.
#pragma once

#include <string>
#include <vector>

#include "omnigen/any_model.hpp"
#include "options.hpp"

namespace omnisim {

// --model M [--formalism F]: M is a compiled-in spec name or a path to a spec (anything ending in .yaml/.yml or
// containing a '/').
const omnigen::AnyModel& find_model(const Options& o);

// The model `name` (as --model takes it) in `formalism`; a spec path is loaded through omnigen::load_spec_model.
const omnigen::AnyModel& model_named(const std::string& name, const std::string& formalism);

// The state from name=value pairs: the model's own state names, or for any formalism the pose and body
// velocities (x, y, phi, v1, v2, omega), converted with the model's body_velocity map. Unnamed entries are 0.
std::vector<double> state_from(const omnigen::AnyModel& m, const std::vector<double>& c, const std::string& list,
                               const std::string& option);

}  // namespace omnisim
