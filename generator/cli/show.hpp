// `omnigen show`: the derived equations, readable (plain text or LaTeX).
#pragma once

#include <ostream>

#include "formalism/plane.hpp"

namespace omnigen {

void show_plane(std::ostream& out, const Spec& spec, const PlaneEquations& eq, bool latex);

// A displayable form of a derived expression: rational functions normalised, terms collected by symbol.
GiNaC::ex tidy(const GiNaC::ex& e);

}  // namespace omnigen
