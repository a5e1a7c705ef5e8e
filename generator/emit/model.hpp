// What a generated header holds, before printing: names, sizes, prepared constants and routines.
// Built from a formalism's equations by a model builder (plane_model.cpp); printed by header.cpp.
#pragma once

#include <string>
#include <vector>

#include "emit/routine.hpp"

namespace omnigen::emit {

struct Named {
  std::string name;
  std::string unit;
  std::string description;
};

// A constant computed once by prepare(p, c) from the parameters.
struct PreparedConstant {
  std::string name;   // c_<what>, e.g. c_Sinv_0_1
  GiNaC::ex value;    // in parameter symbols and earlier constants
  std::string doc;
};

struct Model {
  std::string name;
  std::string formalism;     // "quasi"
  std::string surface = "plane";  // or "sphere"
  std::string spec_file;
  std::string spec_hash;     // FNV-1a 64 of the spec text
  std::string command;       // the command that regenerates it
  std::string summary;       // one paragraph on the equations
  std::vector<Named> states, inputs, params;
  std::vector<std::string> param_values;   // printed defaults (17 digits)
  std::vector<std::string> folded;         // parameters folded to constants
  std::vector<std::string> wheels;
  std::vector<PreparedConstant> constants;
  std::vector<Routine> routines;           // every routine after prepare
  Routine prepare;
  std::vector<std::string> declarations;   // extra namespace-scope lines after default_params (regressor sizes)
};

// 64-bit FNV-1a of a text, as 16 hex digits.
std::string content_hash(const std::string& text);

}  // namespace omnigen::emit
