// A generated plane model behind a runtime interface (names, sizes, and the routines as std::function), so a
// program can pick a model by name. The generated templates stay the fast path for users who know their model.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace omnigen {

struct AnyModel {
  std::string name;
  std::string spec;       // the spec's name (several formalisms share one)
  std::string formalism;  // quasi, chaplygin, pseudoinverse, pseudoinverse_nh
  int nx = 0, nu = 0, np = 0, nc = 0, nw = 0;
  std::vector<std::string> state_names, input_names, param_names, wheel_names;
  std::vector<double> default_params;
  std::function<void(const double* p, double* c)> prepare;
  std::function<void(const double* x, const double* u, const double* c, double* xdot)> rhs;
  std::function<void(const double* x, const double* u, const double* c, double* J)> jac_x;
  std::function<void(const double* x, const double* c, double* rates)> wheel_rates;
  std::function<void(const double* x, const double* u, const double* c, double* lambda)> reactions;  // may be empty
  std::function<void(const double* x, const double* c, double* E)> energy;
  std::function<void(const double* x, const double* zdot, const double* c, double* u)> inverse_dynamics;  // may be empty
  std::function<void(const double* x, const double* c, double* z)> body_velocity;  // (v1, v2, omega); empty for quasi
  // Contact (docs/contact.md; quasi-velocity headers of plane vehicles, else empty): F[2*nw] body frame, N[nw], mu[nw].
  std::function<void(const double* x, const double* u, const double* c, double* F)> contact_forces;
  std::function<void(const double* x, const double* u, const double* c, double* N)> normal_loads;
  std::function<void(const double* c, double* mu)> friction_coefficients;
  std::vector<bool> mu_given;
  bool com_height_given = false;

  bool is_quasi() const { return formalism == "quasi"; }
};

}  // namespace omnigen

// The members every generated header has, from namespace alias m into AnyModel a (used by the macros below).
#define OMNIGEN_ANY_MODEL_COMMON_(m, a)                                                                 \
  a.name = m::model_name;                                                                               \
  a.formalism = m::formalism;                                                                           \
  a.nx = m::nx, a.nu = m::nu, a.np = m::np, a.nc = m::nc, a.nw = m::nw;                                 \
  a.state_names.assign(m::state_names.begin(), m::state_names.end());                                   \
  a.input_names.assign(m::input_names.begin(), m::input_names.end());                                   \
  a.param_names.assign(m::param_names.begin(), m::param_names.end());                                   \
  a.wheel_names.assign(m::wheel_names.begin(), m::wheel_names.end());                                   \
  a.default_params.assign(m::default_params.begin(), m::default_params.end());                          \
  a.prepare = [](const double* p, double* c) { m::prepare(p, c); };                                     \
  a.rhs = [](const double* x, const double* u, const double* c, double* f) { m::rhs(x, u, c, f); };     \
  a.jac_x = [](const double* x, const double* u, const double* c, double* J) { m::jac_x(x, u, c, J); }; \
  a.wheel_rates = [](const double* x, const double* c, double* r) { m::wheel_rates(x, c, r); };         \
  a.energy = [](const double* x, const double* c, double* e) { m::energy(x, c, e); }

// AnyModel of the quasi-velocity header omnigen::models::NS.
#define OMNIGEN_ANY_QUASI_MODEL(NS)                                                                               \
  [] {                                                                                                            \
    namespace m = omnigen::models::NS;                                                                            \
    omnigen::AnyModel a;                                                                                          \
    OMNIGEN_ANY_MODEL_COMMON_(m, a);                                                                              \
    a.spec = m::model_name;                                                                                       \
    a.reactions = [](const double* x, const double* u, const double* c, double* l) { m::reactions(x, u, c, l); }; \
    a.inverse_dynamics = [](const double* x, const double* z, const double* c, double* u) {                       \
      m::inverse_dynamics(x, z, c, u);                                                                            \
    };                                                                                                            \
    return a;                                                                                                     \
  }()

// AnyModel of the quasi-velocity header of a plane vehicle omnigen::models::NS: with its contact routines.
#define OMNIGEN_ANY_PLANE_MODEL(NS)                                                                                  \
  [] {                                                                                                               \
    namespace m = omnigen::models::NS;                                                                               \
    omnigen::AnyModel a = OMNIGEN_ANY_QUASI_MODEL(NS);                                                               \
    a.contact_forces = [](const double* x, const double* u, const double* c, double* F) { m::contact_forces(x, u, c, F); }; \
    a.normal_loads = [](const double* x, const double* u, const double* c, double* N) { m::normal_loads(x, u, c, N); };     \
    a.friction_coefficients = [](const double* c, double* mu) { m::friction_coefficients(c, mu); };                \
    a.mu_given.assign(m::mu_given.begin(), m::mu_given.end());                                                       \
    a.com_height_given = m::com_height_given;                                                                        \
    return a;                                                                                                        \
  }()

// AnyModel of a Chaplygin or pseudo-inverse header omnigen::models::NS derived from the spec named SPEC: states
// (x, y, phi, wheel rates...), body velocities through body_velocity; no reactions or inverse dynamics.
#define OMNIGEN_ANY_CHAPLYGIN_MODEL(NS, SPEC)                                                         \
  [] {                                                                                                \
    namespace m = omnigen::models::NS;                                                                \
    omnigen::AnyModel a;                                                                              \
    OMNIGEN_ANY_MODEL_COMMON_(m, a);                                                                  \
    a.spec = SPEC;                                                                                    \
    a.body_velocity = [](const double* x, const double* c, double* z) { m::body_velocity(x, c, z); }; \
    return a;                                                                                         \
  }()
