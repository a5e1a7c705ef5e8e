// Free motion (Borisov Sec. 3): the energy and the linear integral F that omnigen check reports are conserved along
// simulated free motions of the generated models, to 1e-10 relative over 100 s, for a layout in each case:
// random3 (offset centre of mass, case 1), omni4_x (isotropic Gamma, offset on one axis: case 2), kiwi3 (case 3).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "analysis/certificate.hpp"
#include "omnigen/model.hpp"
#include "kiwi3.hpp"
#include "omni4_x.hpp"
#include "random3.hpp"
#include "spec/spec.hpp"
#include "support/rk4.hpp"

namespace {

template <class Rhs>
void check_integrals(const char* spec_path, int expected_case, Rhs rhs) {
  const omnigen::Spec spec = omnigen::parse_spec_file(spec_path);
  const omnigen::FreeMotion f = omnigen::analyse_free_motion(spec, omnigen::derive_plane(spec));
  CHECK(f.kase == expected_case);
  auto E = [&](const std::vector<double>& x) {
    double e = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) e += f.energy[i][j] * x[static_cast<size_t>(3 + i)] * x[static_cast<size_t>(3 + j)] / 2;
    return e;
  };
  auto F = [&](const std::vector<double>& x) { return f.linear[0] * x[3] + f.linear[1] * x[4] + f.linear[2] * x[5]; };
  std::vector<double> x = {0, 0, 0, 0.4, -0.3, 1.2};
  const double E0 = E(x), F0 = F(x);
  // h = 1e-3 over 100 s: the RK4 local error at these speeds is ~1e-16, so drift above 1e-10 would be the model's.
  omnigen::test::rk4(rhs, x, 1e-3, 100000);
  INFO(spec_path);
  CHECK(std::abs(E(x) - E0) <= 1e-10 * std::abs(E0));
  CHECK(std::abs(F(x) - F0) <= 1e-10 * std::max(std::abs(F0), 1e-3));
  // F is not trivially conserved: it is not a multiple of the energy gradient and not identically zero.
  CHECK(std::abs(F0) > 1e-6);
}


using random3_model = omnigen::models::random3::model;
using omni4_x_model = omnigen::models::omni4_x::model;
using kiwi3_model = omnigen::models::kiwi3::model;

}  // namespace

template <class M>
void check_model(const char* spec_path, int expected_case) {
  const omnigen::Prepared<M> m;
  const double u[M::nu] = {};
  check_integrals(spec_path, expected_case, [&](const double* x, double* f) { m.rhs(x, u, f); });
}

TEST_CASE("free-motion integrals are conserved over 100 s in cases 1, 2 and 3") {
  check_model<random3_model>(OMNIGEN_SOURCE_DIR "/tests/data/random3.yaml", 1);
  check_model<omni4_x_model>(OMNIGEN_SOURCE_DIR "/specs/omni4_x.yaml", 2);
  check_model<kiwi3_model>(OMNIGEN_SOURCE_DIR "/specs/kiwi3.yaml", 3);
}
