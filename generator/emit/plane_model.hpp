// Builds the emission model (prepared constants + routines) of a plane vehicle from its quasi-velocity equations.
#pragma once

#include <string>
#include <vector>

#include "emit/model_builder.hpp"
#include "formalism/plane.hpp"
#include "symbolic/body_friction.hpp"

namespace omnigen::emit {

// Names and units shared by the plane models.
std::vector<Named> plane_pose_info();
std::vector<Named> torque_info(const Vehicle& v);

// The coefficients of the spec's body friction (platform.friction) and the vehicle's centre of mass, as prepared
// constants where they are not numbers (call before finish_constants; only when the spec has body friction).
BodyFrictionCoefficients body_friction_coefficients(ModelBuilder& b, const Spec& spec, const Vehicle& v);

Model build_plane_model(const Spec& spec, const PlaneEquations& eq, const EmitOptions& options);

}  // namespace omnigen::emit
