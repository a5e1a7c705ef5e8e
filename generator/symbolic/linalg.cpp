#include "symbolic/linalg.hpp"

namespace omnigen {

GiNaC::matrix adjugate(const GiNaC::matrix& A) {
  const unsigned k = A.rows();
  GiNaC::matrix adj(k, k);
  for (unsigned i = 0; i < k; ++i)
    for (unsigned j = 0; j < k; ++j) {
      GiNaC::matrix minor(k - 1, k - 1);
      for (unsigned a = 0, ra = 0; a < k; ++a) {
        if (a == j) continue;
        for (unsigned b = 0, cb = 0; b < k; ++b)
          if (b != i) minor(ra, cb++) = A(a, b);
        ++ra;
      }
      adj(i, j) = ((i + j) % 2 ? -1 : 1) * (k == 1 ? GiNaC::ex(1) : minor.determinant());
    }
  return adj;
}

GiNaC::matrix adjugate_inverse(const GiNaC::matrix& A) {
  const GiNaC::ex det = A.determinant();
  return GiNaC::ex_to<GiNaC::matrix>(adjugate(A).mul_scalar(1 / det));
}

}  // namespace omnigen
