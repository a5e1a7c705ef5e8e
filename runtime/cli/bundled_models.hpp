// The models compiled into omnisim: every bundled spec in the quasi, chaplygin and pseudoinverse formalisms.
#pragma once

#include <vector>

#include "omnigen/any_model.hpp"

namespace omnigen {

const std::vector<AnyModel>& bundled_models();

}  // namespace omnigen
