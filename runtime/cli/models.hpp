// Finding the model an omnisim command names: a compiled-in model (by spec name and formalism) or a spec path,
// generated, compiled into a shared library and cached (spec_models.cpp); and building its state from names.
#pragma once

#include <string>
#include <vector>

#include "omnigen/any_model.hpp"
#include "options.hpp"

namespace omnisim {

// --model M [--formalism F]: M is a compiled-in spec name or a path to a spec (anything ending in .yaml/.yml or
// containing a '/').
const omnigen::AnyModel& find_model(const Options& o);

// The model given by a spec path (spec_models.cpp).
const omnigen::AnyModel& load_spec_model(const std::string& spec_path, const std::string& formalism);

// The state from name=value pairs: the model's own state names, or for any formalism the pose and body
// velocities (x, y, phi, v1, v2, omega), converted with the model's body_velocity map. Unnamed entries are 0.
std::vector<double> state_from(const omnigen::AnyModel& m, const std::vector<double>& c, const std::string& list,
                               const std::string& option);

}  // namespace omnisim
