// The model concept every generated header satisfies, and a small value type binding one to its prepared
// constants (Pinocchio's model/data split: the header is the model, Prepared holds the per-parameter data).
#pragma once

#include <array>
#include <concepts>
#include <cstddef>

namespace omnigen {

// What code templated on a model needs. Every generated header emits a type that satisfies it,
// omnigen::models::<name>::model (its sizes, names and routines as static members).
template <class M>
concept GeneratedModel = requires(const double* x, const double* u, const double* c, double* out) {
  { M::nx } -> std::convertible_to<int>;
  { M::nu } -> std::convertible_to<int>;
  { M::np } -> std::convertible_to<int>;
  { M::nc } -> std::convertible_to<int>;
  M::state_names;
  M::input_names;
  M::param_names;
  M::default_params;
  M::prepare(x, out);
  M::rhs(x, u, c, out);
  M::jac_x(x, u, c, out);
};

// A generated model with its prepared constants for one parameter set.
template <class M>
struct Prepared {
  static_assert(GeneratedModel<M>, "M must be a generated model type (omnigen::models::<name>::model)");
  std::array<double, static_cast<size_t>(M::nc) + 1> c{};  // +1: nc may be 0

  Prepared() { M::prepare(M::default_params.data(), c.data()); }
  explicit Prepared(const double* p) { M::prepare(p, c.data()); }

  void rhs(const double* x, const double* u, double* xdot) const { M::rhs(x, u, c.data(), xdot); }
  void jac_x(const double* x, const double* u, double* J) const { M::jac_x(x, u, c.data(), J); }
};

}  // namespace omnigen
