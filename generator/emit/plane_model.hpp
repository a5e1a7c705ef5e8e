// Builds the emission model (prepared constants + routines) of a plane vehicle from its quasi-velocity equations.
#pragma once

#include <string>
#include <vector>

#include "emit/model.hpp"
#include "formalism/plane.hpp"

namespace omnigen::emit {

struct EmitOptions {
  std::vector<std::string> fold;  // parameter names folded to their spec values ("all" folds every one)
  std::string command;            // how the header was produced, for its banner
};

Model build_plane_model(const Spec& spec, const PlaneEquations& eq, const EmitOptions& options);

}  // namespace omnigen::emit
