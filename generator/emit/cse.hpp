// Common-subexpression elimination as its own pure pass (after SymPy's tree_cse): given the roots of one
// routine's outputs in a Dag, return the subexpressions worth a temporary, in an order where each one's operands
// come first (post-order from the first output), and the outputs. Deterministic because the Dag is.
#pragma once

#include <vector>

#include "emit/expr_dag.hpp"

namespace omnigen::emit {

struct CseResult {
  std::vector<int> temporaries;  // node ids, dependency order
};

// `always` are nodes that must become temporaries (named intermediates); others become one when used twice.
CseResult common_subexpressions(const Dag& dag, const std::vector<int>& roots, const std::vector<int>& always = {});

}  // namespace omnigen::emit
