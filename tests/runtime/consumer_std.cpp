// A consumer of the runtime headers and a generated header, compiled by tests/runtime/consumer_std.sh as C++17
// and as C++20 with -Wall -Wextra -Wpedantic -Werror: every runtime header (the fit headers too) and the model
// type requirements. Exits 0 when the templated model (Prepared) and the type-erased one (AnyModel) agree.
#include "omnigen/any_model.hpp"
#include "omnigen/body.hpp"
#include "omnigen/contact.hpp"
#include "omnigen/csv.hpp"
#include "omnigen/input_series.hpp"
#include "omnigen/integrate.hpp"
#include "omnigen/model.hpp"
#include "omnigen/plan.hpp"
#include "omnigen/rosenbrock.hpp"
#include "omnigen/simulate.hpp"
#include "omnigen/simulate_stream.hpp"
#include "omnigen/spline.hpp"
#include "omnigen/track.hpp"
#include "omnigen/units.hpp"
#ifdef CONSUMER_FIT
#include "omnigen/fit.hpp"
#include "omnigen/fit_hints.hpp"
#include "omnigen/fit_log_io.hpp"
#include "omnigen/fit_signals.hpp"
#endif

#include <cmath>
#include <cstdio>

#include "kiwi3.hpp"

namespace k = omnigen::models::kiwi3;
static_assert(omnigen::GeneratedModel<k::model>, "the generated model type meets the requirements");
static_assert(!omnigen::GeneratedModel<int>, "an int is not a model");
struct NoJacobian {  // everything but jac_x
  static constexpr int nx = 1, nu = 1, np = 0, nc = 0;
  static constexpr std::array<const char*, 1> state_names{}, input_names{};
  static constexpr std::array<const char*, 0> param_names{};
  static constexpr std::array<double, 0> default_params{};
  static void prepare(const double*, double*) {}
  static void rhs(const double*, const double*, const double*, double*) {}
};
static_assert(!omnigen::GeneratedModel<NoJacobian>, "a type without jac_x is not a model");

int main() {
  const omnigen::Prepared<k::model> prepared;
  const omnigen::AnyModel any = omnigen::any_model(k::table);
  std::vector<double> c(static_cast<size_t>(any.nc) + 1);
  any.prepare(any.default_params.data(), c.data());
  const double x[6] = {0.1, -0.2, 0.3, 0.4, -0.5, 0.6}, u[3] = {0.05, -0.02, 0.03};
  double a[6], b[6];
  prepared.rhs(x, u, a);
  any.rhs(x, u, c.data(), b);
  for (int i = 0; i < 6; ++i)
    if (a[i] != b[i]) return std::printf("rhs %d: %g != %g\n", i, a[i], b[i]), 1;
  std::printf("ok: C++%ld\n", static_cast<long>(__cplusplus / 100 % 100));
  return 0;
}
