// Coefficients of quadratic and linear forms in chosen variables, read off the expanded expression in one pass.
// (Differentiating a large expression with respect to each variable is far slower: GiNaC differentiates every
// term, including the trigonometric constants of the layout, once per variable.)
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace omnigen {

// Symmetric matrix H with e = 1/2 v^T H v for v = vars; throws std::invalid_argument if e is not such a form.
GiNaC::matrix quadratic_form(const GiNaC::ex& e, const std::vector<GiNaC::ex>& vars);

// Row vector g with e = g . v; throws std::invalid_argument if e is not linear and homogeneous in vars.
std::vector<GiNaC::ex> linear_form(const GiNaC::ex& e, const std::vector<GiNaC::ex>& vars);

}  // namespace omnigen
