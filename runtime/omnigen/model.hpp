// The model concept every generated header satisfies, and a small value type binding one to its prepared
// constants (Pinocchio's model/data split: the header is the model, Prepared holds the per-parameter data).
#pragma once

#include <array>
#include <concepts>
#include <cstddef>

namespace omnigen {

// A generated model namespace wrapped as a type: see OMNIGEN_MODEL_TYPE below.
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
  static_assert(GeneratedModel<M>, "M must wrap a generated omnigen header (OMNIGEN_MODEL_TYPE(ns))");
  std::array<double, static_cast<size_t>(M::nc) + 1> c{};  // +1: nc may be 0

  Prepared() { M::prepare(M::default_params.data(), c.data()); }
  explicit Prepared(const double* p) { M::prepare(p, c.data()); }

  void rhs(const double* x, const double* u, double* xdot) const { M::rhs(x, u, c.data(), xdot); }
  void jac_x(const double* x, const double* u, double* J) const { M::jac_x(x, u, c.data(), J); }
};

}  // namespace omnigen

// Turns the namespace omnigen::models::NS of a generated header into a type that satisfies GeneratedModel.
#define OMNIGEN_MODEL_TYPE(NS)                                                                                  \
  struct NS##_model {                                                                                           \
    static constexpr int nx = omnigen::models::NS::nx, nu = omnigen::models::NS::nu,                            \
                         np = omnigen::models::NS::np, nc = omnigen::models::NS::nc;                            \
    static constexpr const auto& state_names = omnigen::models::NS::state_names;                                \
    static constexpr const auto& input_names = omnigen::models::NS::input_names;                                \
    static constexpr const auto& param_names = omnigen::models::NS::param_names;                                \
    static constexpr const auto& default_params = omnigen::models::NS::default_params;                          \
    template <class T> static void prepare(const T* p, T* c) { omnigen::models::NS::prepare(p, c); }            \
    template <class T> static void rhs(const T* x, const T* u, const T* c, T* f) { omnigen::models::NS::rhs(x, u, c, f); } \
    template <class T> static void jac_x(const T* x, const T* u, const T* c, T* J) { omnigen::models::NS::jac_x(x, u, c, J); } \
  }
