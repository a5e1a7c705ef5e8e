// omnisim fit: identification of inertia, friction and motor parameters from logged runs.
#pragma once

#include <string>
#include <vector>

// argv: the arguments after "fit". Returns the exit status (0, 1 not converged / internal, 2 bad input).
int cmd_fit(const std::vector<std::string>& argv);
