// Prints a Routine as a C++17 function template over the scalar type T: inputs copied to locals first (so an
// output may alias an input), CSE temporaries, then the stores. Unqualified math calls (found by ADL for
// ceres::Jet, by `using std::...` for double and float), literals with 17 significant digits wrapped in T(...),
// small integer powers as products.
#pragma once

#include <set>
#include <string>

#include "emit/routine.hpp"

namespace omnigen::emit {

struct PrintedRoutine {
  std::string code;                 // the function definition
  std::set<std::string> functions;  // math functions it calls
  int operations = 0;               // arithmetic operations and calls, for reports
};

PrintedRoutine print_routine(const Routine& routine);

// 17 significant digits, always a valid double literal.
std::string double_literal(double v);

}  // namespace omnigen::emit
