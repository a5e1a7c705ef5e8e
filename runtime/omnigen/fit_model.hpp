// What identification needs from a generated quasi-velocity model, behind a runtime interface (the model is
// picked by name at run time): sizes, names, prepare, rhs with its Jacobians in x and p, wheel rates, and the
// inertial-parameter regressor with the base-parameter structure of the header.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace omnigen {

struct FitModel {
  std::string name;
  int nx = 0, nu = 0, np = 0, nc = 0, nw = 0, ntheta = 0, nbase = 0;
  std::vector<std::string> state_names, input_names, param_names, wheel_names, theta_names, base_formulas;
  std::vector<int> theta_index, base_columns;
  std::vector<double> default_params;
  std::function<void(const double* p, double* c)> prepare;
  std::function<void(const double* x, const double* u, const double* c, double* xdot)> rhs;
  std::function<void(const double* x, const double* u, const double* c, double* J)> jac_x;
  std::function<void(const double* x, const double* u, const double* p, const double* c, double* J)> jac_p;
  std::function<void(const double* x, const double* c, double* rates)> wheel_rates;
  std::function<void(const double* x, const double* zdot, const double* u, const double* p, double* Y, double* bu)> regressor;

  int param(const std::string& n) const {
    for (int k = 0; k < np; ++k)
      if (param_names[static_cast<size_t>(k)] == n) return k;
    return -1;
  }
};

}  // namespace omnigen

// FitModel of the quasi-velocity header omnigen::models::NS (with its regressor).
#define OMNIGEN_FIT_MODEL(NS)                                                                                     \
  [] {                                                                                                            \
    namespace m = omnigen::models::NS;                                                                            \
    omnigen::FitModel a;                                                                                          \
    a.name = m::model_name;                                                                                       \
    a.nx = m::nx, a.nu = m::nu, a.np = m::np, a.nc = m::nc, a.nw = m::nw, a.ntheta = m::ntheta, a.nbase = m::nbase; \
    a.state_names.assign(m::state_names.begin(), m::state_names.end());                                           \
    a.input_names.assign(m::input_names.begin(), m::input_names.end());                                           \
    a.param_names.assign(m::param_names.begin(), m::param_names.end());                                           \
    a.wheel_names.assign(m::wheel_names.begin(), m::wheel_names.end());                                           \
    a.theta_names.assign(m::theta_names.begin(), m::theta_names.end());                                           \
    a.base_formulas.assign(m::base_formulas.begin(), m::base_formulas.end());                                     \
    a.theta_index.assign(m::theta_index.begin(), m::theta_index.end());                                           \
    a.base_columns.assign(m::base_columns.begin(), m::base_columns.end());                                        \
    a.default_params.assign(m::default_params.begin(), m::default_params.end());                                  \
    a.prepare = [](const double* p, double* c) { m::prepare(p, c); };                                             \
    a.rhs = [](const double* x, const double* u, const double* c, double* f) { m::rhs(x, u, c, f); };             \
    a.jac_x = [](const double* x, const double* u, const double* c, double* J) { m::jac_x(x, u, c, J); };         \
    a.jac_p = [](const double* x, const double* u, const double* p, const double* c, double* J) { m::jac_p(x, u, p, c, J); }; \
    a.wheel_rates = [](const double* x, const double* c, double* r) { m::wheel_rates(x, c, r); };                 \
    a.regressor = [](const double* x, const double* zd, const double* u, const double* p, double* Y, double* b) { \
      m::regressor(x, zd, u, p, Y, b);                                                                            \
    };                                                                                                            \
    return a;                                                                                                     \
  }()
