// A generated model compiled into a shared library: a C table of sizes, names and function pointers that omnisim
// loads with dlopen (models given by spec path), and the AnyModel made from it. The table's layout is versioned
// by OMNIGEN_PLUGIN_ABI: a library built against another layout is rebuilt, never called.
#pragma once

#include <string>

#include "omnigen/any_model.hpp"

#define OMNIGEN_PLUGIN_ABI 1
#define OMNIGEN_PLUGIN_SYMBOL "omnigen_plugin_v1"

extern "C" {
struct omnigen_plugin {
  int abi;          // OMNIGEN_PLUGIN_ABI
  const char* key;  // the cache key it was built for
  const char *name, *formalism;
  int nx, nu, np, nc, nw;
  const char* const *state_names, *const *input_names, *const *param_names, *const *wheel_names;
  const double* default_params;
  void (*prepare)(const double* p, double* c);
  void (*rhs)(const double* x, const double* u, const double* c, double* xdot);
  void (*jac_x)(const double* x, const double* u, const double* c, double* J);
  void (*wheel_rates)(const double* x, const double* c, double* rates);
  void (*energy)(const double* x, const double* c, double* E);
  void (*reactions)(const double* x, const double* u, const double* c, double* lambda);        // may be null
  void (*inverse_dynamics)(const double* x, const double* zdot, const double* c, double* u);  // may be null
  void (*body_velocity)(const double* x, const double* c, double* z);                         // may be null
};
}

// Defines the exported table for the header omnigen::models::NS. QUASI is 1 for a quasi-velocity header
// (reactions, inverse dynamics), 2 for a Chaplygin one (reactions, body velocities; its inverse_dynamics takes
// wheel accelerations, not zdot), 0 for a pseudo-inverse one (body velocities).
#define OMNIGEN_PLUGIN_QUASI_1(m) \
  &m::reactions<double>, &m::inverse_dynamics<double>, nullptr
#define OMNIGEN_PLUGIN_QUASI_2(m) \
  &m::reactions<double>, nullptr, &m::body_velocity<double>
#define OMNIGEN_PLUGIN_QUASI_0(m) \
  nullptr, nullptr, &m::body_velocity<double>
#define OMNIGEN_PLUGIN_TAIL(m, QUASI) OMNIGEN_PLUGIN_QUASI_##QUASI(m)
#define OMNIGEN_PLUGIN(NS, QUASI, KEY)                                                                           \
  extern "C" const omnigen_plugin* omnigen_plugin_v1() {                                                         \
    namespace m = omnigen::models::NS;                                                                           \
    static const omnigen_plugin table = {OMNIGEN_PLUGIN_ABI, KEY, m::model_name, m::formalism, m::nx, m::nu,     \
                                         m::np, m::nc, m::nw, m::state_names.data(), m::input_names.data(),      \
                                         m::param_names.data(), m::wheel_names.data(), m::default_params.data(), \
                                         &m::prepare<double>, &m::rhs<double>, &m::jac_x<double>,                \
                                         &m::wheel_rates<double>, &m::energy<double>,                            \
                                         OMNIGEN_PLUGIN_TAIL(m, QUASI)};                                         \
    return &table;                                                                                               \
  }

namespace omnigen {

inline AnyModel any_model_from_plugin(const omnigen_plugin& t, const std::string& spec_name) {
  AnyModel a;
  a.name = t.name;
  a.spec = spec_name;
  a.formalism = t.formalism;
  a.nx = t.nx, a.nu = t.nu, a.np = t.np, a.nc = t.nc, a.nw = t.nw;
  a.state_names.assign(t.state_names, t.state_names + t.nx);
  a.input_names.assign(t.input_names, t.input_names + t.nu);
  a.param_names.assign(t.param_names, t.param_names + t.np);
  a.wheel_names.assign(t.wheel_names, t.wheel_names + t.nw);
  a.default_params.assign(t.default_params, t.default_params + t.np);
  a.prepare = t.prepare;
  a.rhs = t.rhs;
  a.jac_x = t.jac_x;
  a.wheel_rates = t.wheel_rates;
  a.energy = t.energy;
  if (t.reactions) a.reactions = t.reactions;
  if (t.inverse_dynamics) a.inverse_dynamics = t.inverse_dynamics;
  if (t.body_velocity) a.body_velocity = t.body_velocity;
  return a;
}

}  // namespace omnigen
