// The requirements every generated model type satisfies (GeneratedModel, C++17), and a small value type binding
// one to its prepared constants (Pinocchio's model/data split: the header is the model, Prepared holds the data).
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace omnigen {

// What code templated on a model needs. Every generated header emits a type that satisfies it,
// omnigen::models::<name>::model (its sizes, names and routines as static members). C++17 like the generated
// headers and the rest of the runtime (a C++20 concept would make every consumer C++20): a constexpr bool from
// the detection idiom, used as static_assert(GeneratedModel<M>, ...) or in std::enable_if_t.
namespace detail {

template <class M, class = void>
struct is_generated_model : std::false_type {};

template <class M>
struct is_generated_model<
    M, std::void_t<decltype(M::state_names), decltype(M::input_names), decltype(M::param_names), decltype(M::default_params),
                   decltype(M::prepare(std::declval<const double*>(), std::declval<double*>())),
                   decltype(M::rhs(std::declval<const double*>(), std::declval<const double*>(), std::declval<const double*>(),
                                   std::declval<double*>())),
                   decltype(M::jac_x(std::declval<const double*>(), std::declval<const double*>(), std::declval<const double*>(),
                                     std::declval<double*>()))>>
    : std::bool_constant<std::is_convertible_v<decltype(M::nx), int> && std::is_convertible_v<decltype(M::nu), int> &&
                         std::is_convertible_v<decltype(M::np), int> && std::is_convertible_v<decltype(M::nc), int>> {};

}  // namespace detail

template <class M>
inline constexpr bool GeneratedModel = detail::is_generated_model<M>::value;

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
