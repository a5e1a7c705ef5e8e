// Small symbolic linear algebra that GiNaC's matrix class does not do the way we need: the inverse through the
// adjugate over an unnormalised determinant (matrix::inverse normalises every step, which explodes on layouts
// with symbolic angles).
#pragma once

#include <ginac/ginac.h>

namespace omnigen {

// adj(A), so that A adj(A) = det(A) E.
GiNaC::matrix adjugate(const GiNaC::matrix& A);

// adj(A) / det(A).
GiNaC::matrix adjugate_inverse(const GiNaC::matrix& A);

}  // namespace omnigen
