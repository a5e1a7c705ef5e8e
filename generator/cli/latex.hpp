// `omnigen show --latex`: the derived equations as a complete LaTeX document (amsmath only), with the papers'
// symbols: omega, v_1, psi-dot for wheel rates, tau for axle torques, hatted I and J on the sphere.
#pragma once

#include <ostream>

#include "formalism/plane.hpp"
#include "formalism/sphere.hpp"

namespace omnigen {

void latex_plane(std::ostream& out, const Spec& spec, const PlaneEquations& eq);
void latex_sphere(std::ostream& out, const Spec& spec, const SphereEquations& eq);

// The TeX form of a symbol name: greek names as letters, trailing digits and _suffixes as subscripts,
// rate_<w> as \dot\psi_{w}, tau_<w> as \tau_{w}; anything else as \mathrm with special characters escaped.
std::string tex_name(const std::string& name);

}  // namespace omnigen
