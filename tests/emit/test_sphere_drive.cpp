// Friction and actuators on sphere wheels (issue 18), through the plane's drive model:
//  - tests/data/sphere_friction.yaml (viscous axle friction c_i, torque inputs, gravity): along a DOPRI5 run
//    without inputs, the finite-difference rate of the header's E + U equals -sum c_i rate_i^2 (the power of the
//    axle friction; the constraint reactions do no work);
//  - tests/data/sphere_drive.yaml (PWM, voltage and current actuators, viscous and Coulomb friction): the same
//    motion as the torque-driven Fig. 8b header (generated/sphere_fig8b.hpp, the same geometry) driven by the
//    torques of the DC-motor law written out here, and the same as the Newton-Euler model with those torques;
//    inverse_dynamics returns the inputs that produce a requested omegadot.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "omnigen/integrate.hpp"
#include "sphere_drive.hpp"
#include "sphere_fig8b.hpp"
#include "sphere_friction.hpp"
#include "support/sphere_newton_euler.hpp"

using omnigen::Vec;
namespace drive = omnigen::models::sphere_drive;
namespace fric = omnigen::models::sphere_friction;
namespace torque = omnigen::models::sphere_fig8b;

namespace {

template <class Names>
double named(const Names& names, const std::vector<double>& p, const std::string& n) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == n) return p[i];
  FAIL("no parameter ", n);
  return NAN;
}

template <class Names>
void set(const Names& names, std::vector<double>& p, const std::string& n, double v) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == n) {
      p[i] = v;
      return;
    }
  FAIL("no parameter ", n);
}

// A state with all three angular velocity components and a tilted vertical.
std::vector<double> start_state() {
  const double gx = 0.3, gy = -0.2, gz = 0.9, n = std::sqrt(gx * gx + gy * gy + gz * gz);
  return {1.2, -0.7, 0.9, gx / n, gy / n, gz / n};
}

omnigen::Dopri5Options tight(int nx) {
  omnigen::Dopri5Options opt;
  opt.rtol = 1e-12;
  opt.atol = Vec::Constant(nx, 1e-14);
  return opt;
}

// The actuators of sphere_drive.yaml written out (DC motor, inductance neglected: i = (V - N k rate) / R_m,
// torque N k i), with the axle friction -c rate - f tanh(rate / eps): the axle torque of each wheel at its rate.
struct MotorLaw {
  double kt = 0.02, Rm = 2.5, Vs = 12, c1 = 0.004, c2 = 0.002, c3 = 0.003, f3 = 0.001, eps3 = 0.05;
  double pwm = 0.3, volts = -1.5, amps = 0.8;  // the inputs
  void torques(const double* rate, double* tau) const {
    const double N1 = 16, N2 = 9, N3 = 4;
    tau[0] = N1 * kt * (pwm * Vs - N1 * kt * rate[0]) / Rm - c1 * rate[0];
    tau[1] = N2 * kt * (volts - N2 * kt * rate[1]) / Rm - c2 * rate[1];
    tau[2] = N3 * kt * amps - c3 * rate[2] - f3 * std::tanh(rate[2] / eps3);
  }
};

}  // namespace

TEST_CASE("sphere with viscous axle friction and no input: d(E + U)/dt = -sum c_i rate_i^2 along the run") {
  const std::vector<double> p(fric::default_params.begin(), fric::default_params.end());
  std::vector<double> c(static_cast<size_t>(fric::nc) + 1);
  fric::prepare(p.data(), c.data());
  const double cs[3] = {named(fric::param_names, p, "c1"), named(fric::param_names, p, "c2"), named(fric::param_names, p, "c3")};
  REQUIRE(named(fric::param_names, p, "g") > 0);  // gravity on: E alone is not monotone, E + U must be
  const std::vector<double> u = {0, 0, 0};
  const omnigen::Rhs f = [&](double, const Vec& x, Vec& xdot) {
    xdot.resize(fric::nx);
    fric::rhs(x.data(), u.data(), c.data(), xdot.data());
  };
  // Samples t_k +- h for central differences of E + U.
  const double h = 1e-3;
  std::vector<double> times;
  for (int k = 1; k <= 40; ++k)
    for (double d : {-h, 0.0, h}) times.push_back(0.1 * k + d);
  const std::vector<double> x0 = start_state();
  const auto xs = omnigen::dopri5(f, 0, Eigen::Map<const Vec>(x0.data(), fric::nx), times, tight(fric::nx));
  auto total = [&](const Vec& x) {
    double E, U;
    fric::energy(x.data(), c.data(), &E);
    fric::potential_energy(x.data(), c.data(), &U);
    return E + U;
  };
  double worst = 0, peak = 0;
  for (size_t k = 0; k + 2 < xs.size(); k += 3) {
    const double fd = (total(xs[k + 2]) - total(xs[k])) / (2 * h);
    double rate[3];
    fric::wheel_rates(xs[k + 1].data(), c.data(), rate);
    double power = 0;
    for (int i = 0; i < 3; ++i) power -= cs[i] * rate[i] * rate[i];
    peak = std::max(peak, std::abs(power));
    worst = std::max(worst, std::abs(fd - power));
  }
  INFO("peak friction power " << peak << " W, worst |fd - power| " << worst);
  // The central difference errs by h^2/6 |d^3(E + U)/dt^3| (rates of ~10 rad/s: ~1e-6 of the power); the run's
  // rtol 1e-12 adds 1e-12 |E + U| / h. Friction that did not enter the energy balance would miss by 100 %.
  CHECK(peak > 1e-3);
  CHECK(worst < 1e-5 * peak);
  // The energy falls: the friction dissipates.
  CHECK(total(xs.back()) < total(xs.front()));
}

TEST_CASE("actuator-driven sphere vehicle moves as the torque-driven one under the motor law's torques") {
  // The torque model with the drive spec's inertia and gravity (the parameters share names and meaning).
  std::vector<double> pd(drive::default_params.begin(), drive::default_params.end());
  std::vector<double> pt(torque::default_params.begin(), torque::default_params.end());
  for (const char* n : {"R", "h", "a", "b", "J", "I11", "I22", "I23", "I33", "m", "r0", "g"})
    set(torque::param_names, pt, n, named(drive::param_names, pd, n));
  std::vector<double> cd(static_cast<size_t>(drive::nc) + 1), ct(static_cast<size_t>(torque::nc) + 1);
  drive::prepare(pd.data(), cd.data());
  torque::prepare(pt.data(), ct.data());
  const MotorLaw law;
  REQUIRE(std::string(drive::input_names[0]) == "pwm_w1");
  REQUIRE(std::string(drive::input_names[1]) == "voltage_w2");
  REQUIRE(std::string(drive::input_names[2]) == "current_w3");
  const std::vector<double> u = {law.pwm, law.volts, law.amps};

  const omnigen::Rhs fd = [&](double, const Vec& x, Vec& xdot) {
    xdot.resize(drive::nx);
    drive::rhs(x.data(), u.data(), cd.data(), xdot.data());
  };
  const omnigen::Rhs ft = [&](double, const Vec& x, Vec& xdot) {
    double rate[3], tau[3];
    torque::wheel_rates(x.data(), ct.data(), rate);
    law.torques(rate, tau);
    xdot.resize(torque::nx);
    torque::rhs(x.data(), tau, ct.data(), xdot.data());
  };
  std::vector<double> times;
  for (int k = 0; k <= 50; ++k) times.push_back(0.1 * k);
  const std::vector<double> x0 = start_state();
  const auto xd = omnigen::dopri5(fd, 0, Eigen::Map<const Vec>(x0.data(), 6), times, tight(6));
  const auto xt = omnigen::dopri5(ft, 0, Eigen::Map<const Vec>(x0.data(), 6), times, tight(6));
  double worst = 0, moved = 0;
  for (size_t k = 0; k < xd.size(); ++k) {
    worst = std::max(worst, (xd[k] - xt[k]).lpNorm<Eigen::Infinity>() / std::max(1.0, xt[k].head(3).norm()));
    moved = std::max(moved, (xt[k] - xt[0]).head(3).norm());
  }
  INFO("max |omega| change " << moved << " rad/s, worst difference " << worst);
  CHECK(moved > 0.5);  // the motors change the motion (it is not a trivial comparison)
  // Two runs at rtol 1e-12 of the same ODE written twice: agreement to ~1e-10 over 5 s.
  CHECK(worst < 1e-9);

  // Pointwise against the Newton-Euler model at random states: rhs and reactions with the law's torques; the
  // inverse dynamics returns inputs that give the requested omegadot.
  std::mt19937_64 rng(18);
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  ne::Vehicle v;
  v.R = 0.2, v.g = named(drive::param_names, pd, "g"), v.inside = true;
  const double J = named(drive::param_names, pd, "J"), mass = named(drive::param_names, pd, "m"), r0 = named(drive::param_names, pd, "r0");
  v.wheels = {{{0.06, 0, 0.08}, {-0.8, 0, 0.6}, {0, 1, 0}, 0.1, 0, J, 0},
              {{-0.06, 0, 0.08}, {-0.8, 0, -0.6}, {0, 1, 0}, 0.1, 0, J, 0},
              {{0, 0.05, std::sqrt(3.0) / 20}, {0, std::sqrt(3.0) / 2, -0.5}, {1, 0, 0}, 0.1, 0, J, 0}};
  ne::M3 I;
  I << 0.06, 0, 0, 0, 0.05, 0.006, 0, 0.006, 0.04;
  for (const auto& w : v.wheels) I -= ne::wheel_inertia(w);
  v.m0 = mass, v.c0 = ne::V3(0, 0, r0), v.Ic = I - ne::point_inertia(mass, v.c0);
  double err = 0, inv = 0;
  for (int k = 0; k < 10; ++k) {
    const ne::V3 omega(U(-3, 3), U(-3, 3), U(-3, 3)), gamma = ne::V3(U(-1, 1), U(-1, 1), U(-1, 1)).normalized();
    const double x[6] = {omega(0), omega(1), omega(2), gamma(0), gamma(1), gamma(2)};
    const std::vector<double> rates = ne::solve(v, omega, gamma, {0, 0, 0}).rate;  // rates follow from omega alone
    std::vector<double> tau(3);
    law.torques(rates.data(), tau.data());
    const ne::Result ref = ne::solve(v, omega, gamma, tau);
    double f[6], lam[3];
    drive::rhs(x, u.data(), cd.data(), f);
    drive::reactions(x, u.data(), cd.data(), lam);
    for (int a = 0; a < 3; ++a) {
      err = std::max(err, std::abs(f[a] - ref.omegadot(a)) / std::max(1.0, ref.omegadot.norm()));
      err = std::max(err, std::abs(lam[a] - ref.lambda[static_cast<size_t>(a)]) / std::max(1.0, std::abs(ref.lambda[static_cast<size_t>(a)])));
    }
    const double want[3] = {U(-2, 2), U(-2, 2), U(-2, 2)};
    double uinv[3], g[6];
    drive::inverse_dynamics(x, want, cd.data(), uinv);
    drive::rhs(x, uinv, cd.data(), g);
    for (int a = 0; a < 3; ++a) inv = std::max(inv, std::abs(g[a] - want[a]) / 2);
  }
  INFO("Newton-Euler " << err << ", inverse dynamics " << inv);
  CHECK(err < 1e-12);  // double rounding of two different formulations
  CHECK(inv < 1e-12);
}
