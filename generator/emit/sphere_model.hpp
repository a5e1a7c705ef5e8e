// Builds the emission model of a vehicle on a sphere from its quasi-velocity equations on SO(3) (Borisov Eq. 5.2).
#pragma once

#include "emit/model_builder.hpp"
#include "formalism/sphere.hpp"

namespace omnigen::emit {

Model build_sphere_model(const Spec& spec, const SphereEquations& eq, const EmitOptions& options);

}  // namespace omnigen::emit
