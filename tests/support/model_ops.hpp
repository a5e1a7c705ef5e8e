// Wraps a generated quasi-velocity model namespace in a struct, so tests can be written once as templates over
// models: the runtime's OMNIGEN_MODEL_TYPE (sizes, names, prepare, rhs, jac_x) plus the spec path and the
// routines only the quasi-velocity headers have.
#pragma once

#include "omnigen/model.hpp"

#define OMNIGEN_MODEL_OPS(NS, SPEC_PATH)                                                                    \
  OMNIGEN_MODEL_TYPE(NS);                                                                                   \
  struct NS##_ops : NS##_model {                                                                            \
    static constexpr int nw = omnigen::models::NS::nw;                                                      \
    static constexpr const char* spec = SPEC_PATH;                                                          \
    template <class T> static void rhs_jac_x(const T* x, const T* u, const T* c, T* f, T* J) { omnigen::models::NS::rhs_jac_x(x, u, c, f, J); } \
    template <class T> static void jac_u(const T* x, const T* u, const T* c, T* J) { omnigen::models::NS::jac_u(x, u, c, J); } \
    template <class T> static void jac_p(const T* x, const T* u, const T* p, const T* c, T* J) { omnigen::models::NS::jac_p(x, u, p, c, J); } \
    template <class T> static void wheel_rates(const T* x, const T* c, T* r) { omnigen::models::NS::wheel_rates(x, c, r); } \
    template <class T> static void reactions(const T* x, const T* u, const T* c, T* l) { omnigen::models::NS::reactions(x, u, c, l); } \
    template <class T> static void energy(const T* x, const T* c, T* e) { omnigen::models::NS::energy(x, c, e); } \
    template <class T> static void inverse_dynamics(const T* x, const T* a, const T* c, T* u) { omnigen::models::NS::inverse_dynamics(x, a, c, u); } \
  }
