// The models compiled into omnisim: the quasi-velocity header of every bundled spec (generated/).
#pragma once

#include <vector>

#include "omnigen/any_model.hpp"

namespace omnigen {

const std::vector<AnyModel>& bundled_models();

}  // namespace omnigen
