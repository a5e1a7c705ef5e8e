// The one symbol factory. GiNaC identifies symbols by serial number, not by name, so two `realsymbol("x")`
// are different unknowns; every stage asks this factory and gets the same symbol for the same name.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace omnigen {

const GiNaC::realsymbol& sym(const std::string& name);

}  // namespace omnigen
