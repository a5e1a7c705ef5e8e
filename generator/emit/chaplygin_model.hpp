// Builds the emission model of Chaplygin's equations or of the pseudo-inverse model (same shape: independent
// wheel rates as velocities, state (x, y, phi, rate_<independent wheel>...)).
#pragma once

#include "emit/model_builder.hpp"
#include "formalism/chaplygin.hpp"

namespace omnigen::emit {

// kind: "chaplygin" (with `independent` wheel names, empty = automatic), "pseudoinverse", "pseudoinverse_nh".
// The maps P, W and the mass matrix enter as prepared constants, so the equations stay small for any layout.
Model build_chaplygin_model(const Spec& spec, const PlaneEquations& eq, const std::string& kind,
                            const std::vector<std::string>& independent, const EmitOptions& options);

}  // namespace omnigen::emit
