// A generated model picked at run time (by name, by spec path, from a shared library), read from the table every
// generated header ends with (omnigen/model_table.h): sizes, names, units and the double-precision routines as
// plain function pointers, null where the header has no such routine. It is the one type-erased adaptor: omnisim,
// planning, simulation and identification all take an AnyModel. Code that knows its model at compile time uses
// the header's own type instead (omnigen::models::<name>::model, with Prepared<M> in model.hpp), which also runs
// on other scalar types (float, ceres::Jet).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "omnigen/model_table.h"

namespace omnigen {

using ModelTable = omnigen_model_table_v1;

struct AnyModel {
  const ModelTable* table = nullptr;  // where it was read from (static storage of the header or a loaded library)
  std::string name;
  std::string spec;       // the spec's name (several formalisms share one)
  std::string formalism;  // quasi, chaplygin, pseudoinverse, pseudoinverse_nh
  std::string surface;    // plane, sphere
  int nx = 0, nu = 0, np = 0, nc = 0, nw = 0, nz = 0, ntheta = 0, nbase = 0, nintegrals = 0;
  std::vector<std::string> state_names, state_units, input_names, input_units, param_names, param_units, wheel_names;
  std::vector<double> default_params;
  std::vector<std::string> theta_names, base_formulas;  // regressor (empty without one)
  std::vector<int> theta_index, base_columns;
  decltype(ModelTable::prepare) prepare = nullptr;
  decltype(ModelTable::rhs) rhs = nullptr;
  decltype(ModelTable::jac_x) jac_x = nullptr;
  decltype(ModelTable::rhs_jac_x) rhs_jac_x = nullptr;
  decltype(ModelTable::jac_u) jac_u = nullptr;
  decltype(ModelTable::jac_p) jac_p = nullptr;
  decltype(ModelTable::wheel_rates) wheel_rates = nullptr;
  decltype(ModelTable::body_velocity) body_velocity = nullptr;  // (v1, v2, omega); null for quasi
  decltype(ModelTable::reactions) reactions = nullptr;
  decltype(ModelTable::energy) energy = nullptr;
  decltype(ModelTable::potential_energy) potential_energy = nullptr;
  decltype(ModelTable::integrals) integrals = nullptr;
  decltype(ModelTable::inverse_dynamics) inverse_dynamics = nullptr;
  decltype(ModelTable::regressor) regressor = nullptr;
  decltype(ModelTable::base_parameters) base_parameters = nullptr;
  // Contact (docs/contact.md; quasi-velocity and Chaplygin headers of plane vehicles and sphere headers, else null):
  // F[2*nw] body frame on the plane, F[3*nw] body axes on a sphere (force_components in contact.hpp), N[nw], mu[nw].
  decltype(ModelTable::contact_forces) contact_forces = nullptr;
  decltype(ModelTable::normal_loads) normal_loads = nullptr;
  decltype(ModelTable::friction_coefficients) friction_coefficients = nullptr;
  // Sphere headers: unit contact directions d[3*nw] (body frame) from c; null for the plane.
  decltype(ModelTable::contact_directions) contact_directions = nullptr;
  std::vector<bool> mu_given;  // per wheel: the spec gives mu (mu > 0 at the defaults; a given mu must be > 0)
  bool com_height_given = false;

  bool is_quasi() const { return formalism == "quasi"; }
  // Index of parameter n, or -1.
  int param(const std::string& n) const {
    for (int k = 0; k < np; ++k)
      if (param_names[static_cast<size_t>(k)] == n) return k;
    return -1;
  }
};

// The AnyModel of table t (e.g. omnigen::models::kiwi3::table); spec names the spec it was derived from (default:
// the model's name). Throws std::invalid_argument for a table of another layout version.
inline AnyModel any_model(const ModelTable& t, const std::string& spec = "") {
  if (t.version != OMNIGEN_MODEL_TABLE_VERSION)
    throw std::invalid_argument("model table of layout version " + std::to_string(t.version) + ", expected " +
                                std::to_string(OMNIGEN_MODEL_TABLE_VERSION));
  auto strings = [](const char* const* v, int n) {
    return v ? std::vector<std::string>(v, v + n) : std::vector<std::string>(static_cast<size_t>(n));
  };
  AnyModel a;
  a.table = &t;
  a.name = t.name;
  a.spec = spec.empty() ? a.name : spec;
  a.formalism = t.formalism;
  a.surface = t.surface;
  a.nx = t.nx, a.nu = t.nu, a.np = t.np, a.nc = t.nc, a.nw = t.nw, a.nz = t.nz;
  a.ntheta = t.ntheta, a.nbase = t.nbase, a.nintegrals = t.nintegrals;
  a.state_names = strings(t.state_names, t.nx), a.state_units = strings(t.state_units, t.nx);
  a.input_names = strings(t.input_names, t.nu), a.input_units = strings(t.input_units, t.nu);
  a.param_names = strings(t.param_names, t.np), a.param_units = strings(t.param_units, t.np);
  a.wheel_names = strings(t.wheel_names, t.nw);
  if (t.np) a.default_params.assign(t.default_params, t.default_params + t.np);
  if (t.ntheta) {
    a.theta_names = strings(t.theta_names, t.ntheta);
    a.theta_index.assign(t.theta_index, t.theta_index + t.ntheta);
  }
  if (t.nbase) {
    a.base_formulas = strings(t.base_formulas, t.nbase);
    a.base_columns.assign(t.base_columns, t.base_columns + t.nbase);
  }
  a.prepare = t.prepare, a.rhs = t.rhs, a.jac_x = t.jac_x, a.rhs_jac_x = t.rhs_jac_x, a.jac_u = t.jac_u;
  a.jac_p = t.jac_p, a.wheel_rates = t.wheel_rates, a.body_velocity = t.body_velocity, a.reactions = t.reactions;
  a.energy = t.energy, a.potential_energy = t.potential_energy, a.integrals = t.integrals;
  a.inverse_dynamics = t.inverse_dynamics, a.regressor = t.regressor, a.base_parameters = t.base_parameters;
  a.contact_forces = t.contact_forces, a.normal_loads = t.normal_loads, a.friction_coefficients = t.friction_coefficients;
  a.com_height_given = t.com_height_given != 0;
  a.contact_directions = t.contact_directions;
  a.mu_given.assign(static_cast<size_t>(a.nw), false);
  if (a.friction_coefficients && a.prepare) {
    std::vector<double> c(static_cast<size_t>(a.nc)), mu(static_cast<size_t>(a.nw));
    a.prepare(a.default_params.data(), c.data());
    a.friction_coefficients(c.data(), mu.data());
    for (size_t i = 0; i < mu.size(); ++i) a.mu_given[i] = mu[i] > 0;
  }
  return a;
}

}  // namespace omnigen
