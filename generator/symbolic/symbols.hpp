// The one symbol factory. GiNaC identifies symbols by serial number, not by name, so two `realsymbol("x")`
// are different unknowns; every stage asks this factory and gets the same symbol for the same name.
#pragma once

#include <ginac/ginac.h>

#include <set>
#include <string>

namespace omnigen {

const GiNaC::realsymbol& sym(const std::string& name);

// The names of the symbols in e, added to out.
void collect_symbol_names(const GiNaC::ex& e, std::set<std::string>& out);
std::set<std::string> symbol_names(const GiNaC::ex& e);

}  // namespace omnigen
