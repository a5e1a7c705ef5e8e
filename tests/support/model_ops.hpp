// Wraps a generated model namespace in a struct, so tests can be written once as templates over models.
#pragma once

#define OMNIGEN_MODEL_OPS(NS, SPEC_PATH)                                                                    \
  struct NS##_ops {                                                                                         \
    static constexpr int nx = omnigen::models::NS::nx, nu = omnigen::models::NS::nu,                        \
                         np = omnigen::models::NS::np, nc = omnigen::models::NS::nc,                        \
                         nw = omnigen::models::NS::nw;                                                      \
    static constexpr const char* spec = SPEC_PATH;                                                          \
    static constexpr const auto& default_params = omnigen::models::NS::default_params;                      \
    static constexpr const auto& param_names = omnigen::models::NS::param_names;                            \
    template <class T> static void prepare(const T* p, T* c) { omnigen::models::NS::prepare(p, c); }        \
    template <class T> static void rhs(const T* x, const T* u, const T* c, T* f) { omnigen::models::NS::rhs(x, u, c, f); } \
    template <class T> static void jac_x(const T* x, const T* u, const T* c, T* J) { omnigen::models::NS::jac_x(x, u, c, J); } \
    template <class T> static void rhs_jac_x(const T* x, const T* u, const T* c, T* f, T* J) { omnigen::models::NS::rhs_jac_x(x, u, c, f, J); } \
    template <class T> static void jac_u(const T* x, const T* u, const T* c, T* J) { omnigen::models::NS::jac_u(x, u, c, J); } \
    template <class T> static void jac_p(const T* x, const T* u, const T* p, const T* c, T* J) { omnigen::models::NS::jac_p(x, u, p, c, J); } \
    template <class T> static void wheel_rates(const T* x, const T* c, T* r) { omnigen::models::NS::wheel_rates(x, c, r); } \
    template <class T> static void reactions(const T* x, const T* u, const T* c, T* l) { omnigen::models::NS::reactions(x, u, c, l); } \
    template <class T> static void energy(const T* x, const T* c, T* e) { omnigen::models::NS::energy(x, c, e); } \
    template <class T> static void inverse_dynamics(const T* x, const T* a, const T* c, T* u) { omnigen::models::NS::inverse_dynamics(x, a, c, u); } \
  }
