// omnisim slip: the body travel a log's wheels claim against its external pose (camera), per run.
#pragma once

#include <string>
#include <vector>

// argv: the arguments after "slip". Returns the exit status (0, 2 bad input).
int cmd_slip(const std::vector<std::string>& argv);
