// Prints a Model as one self-contained C++17 header (only <cmath> and <array>), with its ABI documented on top.
#pragma once

#include <string>

#include "emit/model.hpp"

namespace omnigen::emit {

std::string print_header(const Model& model);

}  // namespace omnigen::emit
