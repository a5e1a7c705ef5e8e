// omnisim fit: identification of inertia, friction and motor parameters from logged runs.
#pragma once

#include "command_line.hpp"

// Declares `omnisim fit` under `root`; its run() returns the exit status (0, 1 not converged / internal, 2 bad input).
omnigen::command_line::Command add_fit_command(CLI::App& root, omnigen::command_line::Help& help);
