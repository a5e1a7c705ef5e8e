// Builds the emission model of Chaplygin's equations or of the pseudo-inverse model (same shape: independent
// wheel rates as velocities, state (x, y, phi, rate_<independent wheel>...)).
#pragma once

#include "emit/model_builder.hpp"
#include "formalism/chaplygin.hpp"

namespace omnigen::emit {

Model build_chaplygin_model(const Spec& spec, const PlaneEquations& eq, const ChaplyginEquations& ch,
                            const EmitOptions& options);

}  // namespace omnigen::emit
