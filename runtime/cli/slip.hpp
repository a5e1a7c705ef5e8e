// omnisim slip: the body travel a log's wheels claim against its external pose (camera), per run.
#pragma once

#include "command_line.hpp"

// Declares `omnisim slip` under `root`; its run() returns the exit status (0, 2 bad input).
omnigen::command_line::Command add_slip_command(CLI::App& root, omnigen::command_line::Help& help);
