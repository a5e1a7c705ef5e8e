// Builds the emission model (prepared constants + routines) of a plane vehicle from its quasi-velocity equations.
#pragma once

#include <string>
#include <vector>

#include "emit/model_builder.hpp"
#include "formalism/plane.hpp"

namespace omnigen::emit {

// Names and units shared by the plane models.
std::vector<Named> plane_pose_info();
std::vector<Named> torque_info(const Vehicle& v);

Model build_plane_model(const Spec& spec, const PlaneEquations& eq, const EmitOptions& options);

}  // namespace omnigen::emit
