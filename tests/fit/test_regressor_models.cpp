// The generated regressor, friction and actuator routines at random states against independent numbers:
//  - residual Y theta - bu is zero at zdot = rhs(x, u) (the forward dynamics, derived with S^-1), and the base
//    parameters reproduce Y theta;
//  - the friction / PWM-motor models against the plain torque model fed with axle torques computed here by hand
//    from the friction law and the DC-motor equation;
//  - inverse_dynamics with actuators inverts rhs.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "kiwi3.hpp"
#include "kiwi3_friction.hpp"
#include "kiwi3_pwm.hpp"
#include "support/central_differences.hpp"
#include "zeidis2019.hpp"

namespace {

#define REGRESSOR_MODEL(NS)                                                                                      \
  struct NS##_r {                                                                                                \
    static constexpr int nx = omnigen::models::NS::nx, nu = omnigen::models::NS::nu,                             \
                         nc = omnigen::models::NS::nc, nt = omnigen::models::NS::ntheta, nb = omnigen::models::NS::nbase; \
    static constexpr const auto& defaults = omnigen::models::NS::default_params;                                 \
    static constexpr const auto& theta_index = omnigen::models::NS::theta_index;                                 \
    static constexpr const auto& base_columns = omnigen::models::NS::base_columns;                               \
    static void prepare(const double* p, double* c) { omnigen::models::NS::prepare(p, c); }                      \
    static void rhs(const double* x, const double* u, const double* c, double* f) { omnigen::models::NS::rhs(x, u, c, f); } \
    static void regressor(const double* x, const double* a, const double* u, const double* p, double* Y, double* bu) { \
      omnigen::models::NS::regressor(x, a, u, p, Y, bu);                                                         \
    }                                                                                                            \
    static void base(const double* p, double* b) { omnigen::models::NS::base_parameters(p, b); }                 \
  }
REGRESSOR_MODEL(zeidis2019);
REGRESSOR_MODEL(kiwi3);
REGRESSOR_MODEL(kiwi3_friction);
REGRESSOR_MODEL(kiwi3_pwm);

template <class M>
void check_regressor(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> p(M::defaults.begin(), M::defaults.end());
    for (auto& v : p) v *= 1 + 0.2 * U(rng);  // parameters perturbed by up to 20 %
    std::vector<double> c(M::nc + 1), x(M::nx), u(M::nu), f(M::nx), Y(3 * M::nt + 1), bu(3), beta(M::nb + 1);
    M::prepare(p.data(), c.data());
    for (auto& v : x) v = 2 * U(rng);
    for (auto& v : u) v = 0.5 * U(rng);
    M::rhs(x.data(), u.data(), c.data(), f.data());
    M::regressor(x.data(), f.data() + 3, u.data(), p.data(), Y.data(), bu.data());
    M::base(p.data(), beta.data());
    for (int a = 0; a < 3; ++a) {
      double yt = 0, yb = 0, scale = std::abs(bu[a]);
      for (int j = 0; j < M::nt; ++j) {
        yt += Y[a * M::nt + j] * p[M::theta_index[j]];
        scale += std::abs(Y[a * M::nt + j] * p[M::theta_index[j]]);
      }
      for (int k = 0; k < M::nb; ++k) yb += Y[a * M::nt + M::base_columns[k]] * beta[k];
      // The residual is a sum of terms of size `scale`; double rounding in S^-1 and the sums: 1e-12 relative.
      CHECK(std::abs(yt - bu[a]) <= 1e-12 * scale);
      CHECK(std::abs(yt - yb) <= 1e-12 * scale);
    }
  }
}

// jac_x, jac_u, rhs_jac_x and jac_p of a model with Coulomb friction (tanh of each wheel's rate) against central
// differences of rhs (through prepare for jac_p). Step 1e-6: the truncation error, h^2/6 times the third derivative,
// with tanh's third derivative up to 2/eps^3 (eps = 0.01: 2e6) stays below ~1e-6 of the entries; 1e-5 of the
// largest entry allows it.
template <class M>
void check_jacobians(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  constexpr int nx = M::nx, nu = M::nu, np = M::np;
  const std::vector<double> p(M::default_params.begin(), M::default_params.end());
  std::vector<double> c(M::nc);
  M::prepare(p.data(), c.data());
  auto near = [](const std::vector<double>& J, const std::vector<double>& fd) {
    double scale = 1;
    for (double v : fd) scale = std::max(scale, std::abs(v));
    for (size_t k = 0; k < J.size(); ++k) {
      CAPTURE(k);
      CHECK(std::abs(J[k] - fd[k]) <= 1e-5 * scale);
    }
  };
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> x(nx), u(nu), Jx(nx * nx), Ju(nx * nu), Jp(nx * np), f(nx), Jboth(nx * nx);
    for (auto& v : x) v = 0.1 * U(rng);  // small rates: the wheels' tanh(rate / eps) away from saturation
    for (auto& v : u) v = 0.3 * U(rng);
    M::jac_x(x.data(), u.data(), c.data(), Jx.data());
    M::jac_u(x.data(), u.data(), c.data(), Ju.data());
    M::jac_p(x.data(), u.data(), p.data(), c.data(), Jp.data());
    M::rhs_jac_x(x.data(), u.data(), c.data(), f.data(), Jboth.data());
    CHECK(Jboth == Jx);
    near(Jx, central([&](const std::vector<double>& xx, std::vector<double>& out) { M::rhs(xx.data(), u.data(), c.data(), out.data()); }, x, nx, 1e-6));
    near(Ju, central([&](const std::vector<double>& uu, std::vector<double>& out) { M::rhs(x.data(), uu.data(), c.data(), out.data()); }, u, nx, 1e-6));
    near(Jp, central([&](const std::vector<double>& pp, std::vector<double>& out) {
      std::vector<double> cp(M::nc);
      M::prepare(pp.data(), cp.data());
      M::rhs(x.data(), u.data(), cp.data(), out.data());
    }, p, nx, 1e-6));
  }
}

}  // namespace

TEST_CASE("friction and PWM models: jac_x, jac_u, rhs_jac_x, jac_p against central differences of rhs") {
  check_jacobians<omnigen::models::kiwi3_friction::model>(11);
  check_jacobians<omnigen::models::kiwi3_pwm::model>(12);
}

TEST_CASE("regressor: Y theta - bu = 0 on the equations of motion, Y theta = Y_base beta") {
  check_regressor<zeidis2019_r>(1);
  check_regressor<kiwi3_r>(2);
  check_regressor<kiwi3_friction_r>(3);
  check_regressor<kiwi3_pwm_r>(4);
}

TEST_CASE("friction and the PWM motor are the plain model with axle torques computed by hand") {
  namespace plain = omnigen::models::kiwi3;
  namespace fr = omnigen::models::kiwi3_friction;
  namespace pw = omnigen::models::kiwi3_pwm;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  std::array<double, plain::nc> cp{};
  std::array<double, fr::nc> cf{};
  std::array<double, pw::nc> cw{};
  plain::prepare(plain::default_params.data(), cp.data());
  fr::prepare(fr::default_params.data(), cf.data());
  pw::prepare(pw::default_params.data(), cw.data());
  const double b = 0.002, cc = 0.01, eps[3] = {0.01, 0.01, 0.05};
  const double kt = 0.02, Ra = 1.5, N = 10, Vs = 12;
  for (int trial = 0; trial < 20; ++trial) {
    double x[6], u[3], rates[3], tau[3], f0[6], f1[6];
    for (auto& v : x) v = U(rng);
    for (auto& v : u) v = 0.3 * U(rng);
    plain::wheel_rates(x, cp.data(), rates);
    // Friction: tau_axle = u - b rate - c tanh(rate / eps).
    for (int i = 0; i < 3; ++i) tau[i] = u[i] - b * rates[i] - cc * std::tanh(rates[i] / eps[i]);
    plain::rhs(x, tau, cp.data(), f0);
    fr::rhs(x, u, cf.data(), f1);
    for (int k = 0; k < 6; ++k) CHECK(f1[k] == doctest::Approx(f0[k]).epsilon(1e-12));
    // DC motor: current (Vs pwm - kt N rate) / Ra, axle torque N kt current, minus friction (eps 0.01 everywhere).
    for (int i = 0; i < 3; ++i)
      tau[i] = N * kt * (Vs * u[i] - kt * N * rates[i]) / Ra - b * rates[i] - cc * std::tanh(rates[i] / 0.01);
    plain::rhs(x, tau, cp.data(), f0);
    pw::rhs(x, u, cw.data(), f1);
    for (int k = 0; k < 6; ++k) CHECK(f1[k] == doctest::Approx(f0[k]).epsilon(1e-12));
    // inverse_dynamics returns the PWM that produces these accelerations.
    double pwm[3];
    pw::inverse_dynamics(x, f1 + 3, cw.data(), pwm);
    for (int i = 0; i < 3; ++i) CHECK(pwm[i] == doctest::Approx(u[i]).epsilon(1e-10));
  }
}
