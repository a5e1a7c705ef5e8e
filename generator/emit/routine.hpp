// A routine to emit: its name, ordered arguments, which symbols it reads from which argument, named intermediate
// definitions, and its outputs with their storage. Kept apart from CSE and printing (SymPy's codegen.Routine).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace omnigen::emit {

struct Argument {
  std::string name;        // C++ parameter name: x, u, c, p, xdot, J, ...
  bool output = false;
  std::string size;        // documented size, e.g. "nx", "nx*nx"
  std::string doc;         // one line
};

// Symbols read from an input argument: names[i] is element i; the local copy is prefix + name.
struct InputBinding {
  std::string argument;
  std::vector<std::string> names;
  std::string prefix;
};

struct Output {
  std::string argument;
  int index;
  GiNaC::ex value;
};

struct Routine {
  std::string name;
  std::string doc;                          // what it computes, in one or two lines
  std::vector<Argument> arguments;          // in signature order
  std::vector<InputBinding> inputs;
  std::vector<std::pair<std::string, GiNaC::ex>> locals;  // named intermediates, each may use earlier ones
  std::vector<Output> outputs;
  std::vector<std::string> zero_fill;       // output arguments to clear first (sparse matrices), with their size
};

}  // namespace omnigen::emit
