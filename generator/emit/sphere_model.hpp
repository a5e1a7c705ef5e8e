// Builds the emission model of a vehicle on a sphere from its quasi-velocity equations on SO(3) (Borisov Eq. 5.2).
#pragma once

#include "emit/model_builder.hpp"
#include "formalism/sphere.hpp"

namespace omnigen::emit {

// Derives the equations itself: the wheel vectors (centres, axles, roller axes) that are not plain numbers or
// parameters become prepared constants first, so the derivation and jac_p work on their symbols.
Model build_sphere_model(const Spec& spec, const EmitOptions& options);

}  // namespace omnigen::emit
