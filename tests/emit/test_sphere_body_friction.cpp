// Body friction on a sphere (platform.friction; docs/sphere.md, "Body friction") in the generated headers of
// tests/data/sphere_body_friction3.yaml (inside, 3 wheels) and sphere_body_friction4.yaml (outside, 4 wheels), with
// tilted rollers, massive wheels, an off-centre platform, gravity and viscous axle friction on w0, against
// references written here:
//  - rhs and reactions against the Newton-Euler model (tests/support/sphere_newton_euler.hpp) with the friction's
//    moment about the sphere's centre O added, computed here from the law as the issue states it: the force
//    -F v_c / sqrt(|v_c|^2 + v0^2) - cv v_c at the whole vehicle's centre of mass r_c (found here body by body),
//    v_c = omega x r_c (the body turns about O), and the moment -Mz w_n / sqrt(w_n^2 + w0^2) - cz w_n about the
//    radius n = r_c / |r_c| through it, w_n = (omega, n);
//  - jac_x, jac_u, jac_p against central differences; inverse_dynamics inverts rhs;
//  - the energy balance along a DOPRI5 run without inputs: d(E + U)/dt = F_c . v_c + M w_n - c0 rate_w0^2, the
//    power of the friction forces (the constraint reactions do no work);
//  - normal_loads: the whole vehicle's linear momentum balance with the friction force,
//    sum_i N_i e_i + sum_i F_i + F_c = m a_G + m g gamma, a_G from the Newton-Euler omegadot.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "omnigen/integrate.hpp"
#include "sphere_body_friction3.hpp"
#include "sphere_body_friction4.hpp"
#include "support/central_differences.hpp"
#include "support/parameters_by_name.hpp"
#include "support/sphere_newton_euler.hpp"

namespace {

namespace b3 = omnigen::models::sphere_body_friction3;
namespace b4 = omnigen::models::sphere_body_friction4;
using omnigen::Vec;
// The layout by the spec's own definitions (wheels: ne::spec_wheels); the spec gives the vehicle's totals about the
// centre (mass m, centre of mass (cx, cy, cz), inertia I), the platform is what remains after the wheels.
ne::Vehicle layout(const Param& p, int nw, bool inside) {
  ne::Vehicle v;
  v.R = p("R"), v.g = p("g"), v.inside = inside;
  v.wheels = ne::spec_wheels(p, nw, inside);
  ne::M3 I;
  I << p("I11"), p("I12"), p("I13"), p("I12"), p("I22"), p("I23"), p("I13"), p("I23"), p("I33");
  double m0 = p("m");
  ne::V3 first = p("m") * ne::V3(p("cx"), p("cy"), p("cz"));
  for (const auto& w : v.wheels) {
    m0 -= w.m;
    first -= w.m * w.r;
    I -= ne::point_inertia(w.m, w.r) + ne::wheel_inertia(w);
  }
  v.m0 = m0;
  v.c0 = first / m0;
  v.Ic = I - ne::point_inertia(m0, v.c0);
  REQUIRE(m0 > 0);
  REQUIRE(Eigen::SelfAdjointEigenSolver<ne::M3>(v.Ic).eigenvalues().minCoeff() > 0);  // a physical platform
  return v;
}

struct Mass {
  double total = 0;
  ne::V3 moment = ne::V3::Zero();  // first moment about O
};
Mass mass_of(const ne::Vehicle& v) {
  Mass m{v.m0, v.m0 * v.c0};
  for (const auto& w : v.wheels) m.total += w.m, m.moment += w.m * w.r;
  return m;
}

// The body friction at omega: its force at the centre of mass, its moment about O and its power.
struct Law {
  double F, cv, Mz, cz, v0, w0;
};
struct Load {
  ne::V3 force, moment_about_O;
  double power;
};
Load body_friction(const Law& k, const ne::Vehicle& v, const ne::V3& omega) {
  const Mass m = mass_of(v);
  const ne::V3 rc = m.moment / m.total, vc = omega.cross(rc), n = rc.normalized();
  const ne::V3 F = -(k.F / std::sqrt(vc.squaredNorm() + k.v0 * k.v0) + k.cv) * vc;
  const double wn = omega.dot(n), M = -k.Mz * wn / std::sqrt(wn * wn + k.w0 * k.w0) - k.cz * wn;
  return {F, rc.cross(F) + M * n, F.dot(vc) + M * wn};
}

template <class Model>
struct Case {
  std::vector<double> p;
  ne::Vehicle v;
  Law law;
  double c0;  // viscous axle friction of w0
};

template <class Model, class Names>
Case<Model> case_of(const Names& names, int nw, bool inside) {
  Case<Model> k;
  k.p.assign(Model::default_params.begin(), Model::default_params.end());
  const Param p = params_of(names, k.p);
  k.v = layout(p, nw, inside);
  k.law = {p("F"), p("cv"), p("Mz"), p("czb"), p("v0"), p("w0")};
  k.c0 = p("c0");
  return k;
}

// The axle torques of the Newton-Euler model: the inputs, minus c0 rate on w0.
std::vector<double> axle_torques(const ne::Vehicle& v, double c0, const ne::V3& omega, const ne::V3& gamma, const std::vector<double>& u) {
  std::vector<double> tau = u;
  tau[0] -= c0 * ne::solve(v, omega, gamma, std::vector<double>(u.size(), 0.0)).rate[0];  // rates follow from omega
  return tau;
}

struct Worst {
  double rhs = 0, reactions = 0, inverse = 0, balance = 0, friction_share = 0;
};

template <class Model>
Worst check_pointwise(const Case<Model>& k, unsigned seed) {
  const size_t n = k.v.wheels.size();
  std::vector<double> c(static_cast<size_t>(Model::nc) + 1);
  Model::prepare(k.p.data(), c.data());
  const Mass mass = mass_of(k.v);
  std::mt19937_64 rng(seed);
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  Worst w;
  for (int t = 0; t < 30; ++t) {
    // Turn rates from 0.01 to 3 rad/s: v_c from below the smoothing speed v0 to well above it.
    const double scale = std::pow(10.0, -2 + 2.5 * (t % 10) / 9.0);
    const ne::V3 omega = scale * ne::V3(U(-1, 1), U(-1, 1), U(-1, 1)), gamma = ne::V3(U(-1, 1), U(-1, 1), U(-1, 1)).normalized();
    std::vector<double> u(n);
    for (auto& x : u) x = U(-0.3, 0.3);
    const Load load = body_friction(k.law, k.v, omega);
    const std::vector<double> tau = axle_torques(k.v, k.c0, omega, gamma, u);
    const ne::Result ref = ne::solve(k.v, omega, gamma, tau, load.moment_about_O);
    const ne::Result bare = ne::solve(k.v, omega, gamma, tau);
    const double x[6] = {omega(0), omega(1), omega(2), gamma(0), gamma(1), gamma(2)};
    double f[6];
    std::vector<double> lam(n), F(3 * n), N(n);
    Model::rhs(x, u.data(), c.data(), f);
    Model::reactions(x, u.data(), c.data(), lam.data());
    Model::contact_forces(x, u.data(), c.data(), F.data());
    Model::normal_loads(x, u.data(), c.data(), N.data());
    const double acc = std::max(1.0, ref.omegadot.norm());
    for (int a = 0; a < 3; ++a) w.rhs = std::max(w.rhs, std::abs(f[a] - ref.omegadot(a)) / acc);
    for (size_t i = 0; i < n; ++i) w.reactions = std::max(w.reactions, std::abs(lam[i] - ref.lambda[i]) / std::max(1.0, std::abs(ref.lambda[i])));
    w.friction_share = std::max(w.friction_share, (ref.omegadot - bare.omegadot).norm() / acc);
    // Linear momentum: sum N_i e_i + sum F_i + F_c = m a_G + m g gamma (e_i toward the centre inside, away outside).
    ne::V3 lhs = load.force;
    for (size_t i = 0; i < n; ++i)
      lhs += N[i] * (k.v.inside ? -1.0 : 1.0) * k.v.wheels[i].r.normalized() + ne::V3(F[3 * i], F[3 * i + 1], F[3 * i + 2]);
    const ne::V3 rhs = ref.omegadot.cross(mass.moment) + omega.cross(omega.cross(mass.moment)) + mass.total * k.v.g * gamma;
    w.balance = std::max(w.balance, (lhs - rhs).norm() / (mass.total * k.v.g + load.force.norm()));
    // inverse_dynamics: the inputs for a requested omegadot, back through rhs.
    const double want[3] = {U(-2, 2), U(-2, 2), U(-2, 2)};
    std::vector<double> uinv(n);
    double g[6];
    Model::inverse_dynamics(x, want, c.data(), uinv.data());
    Model::rhs(x, uinv.data(), c.data(), g);
    for (int a = 0; a < 3; ++a) w.inverse = std::max(w.inverse, std::abs(g[a] - want[a]) / 2);
  }
  return w;
}

// jac_x, jac_u, jac_p against central differences of prepare + rhs. Step 1e-6: truncation ~1e-12 and rounding
// ~1e-10 relative to the entries, compared at 1e-6 of the largest entry of each Jacobian.
template <class Model>
double check_jacobians(const std::vector<double>& p, const std::vector<double>& x, const std::vector<double>& u) {
  std::vector<double> c(static_cast<size_t>(Model::nc) + 1);
  Model::prepare(p.data(), c.data());
  std::vector<double> Jx(Model::nx * Model::nx), Ju(Model::nx * Model::nu), Jp(Model::nx * Model::np);
  Model::jac_x(x.data(), u.data(), c.data(), Jx.data());
  Model::jac_u(x.data(), u.data(), c.data(), Ju.data());
  Model::jac_p(x.data(), u.data(), p.data(), c.data(), Jp.data());
  double worst = 0;
  auto compare = [&worst](const std::vector<double>& J, const std::vector<double>& D, const char* what) {
    double scale = 0;
    for (double d : D) scale = std::max(scale, std::abs(d));
    for (size_t k = 0; k < J.size(); ++k) {
      INFO(what, " entry ", k, ": ", J[k], " vs finite differences ", D[k]);
      CHECK(std::abs(J[k] - D[k]) <= 1e-6 * scale);
      worst = std::max(worst, std::abs(J[k] - D[k]) / scale);
    }
  };
  compare(Jx, central([&](const std::vector<double>& xx, std::vector<double>& f) { Model::rhs(xx.data(), u.data(), c.data(), f.data()); }, x, Model::nx, 1e-6), "jac_x");
  compare(Ju, central([&](const std::vector<double>& uu, std::vector<double>& f) { Model::rhs(x.data(), uu.data(), c.data(), f.data()); }, u, Model::nx, 1e-6), "jac_u");
  compare(Jp, central([&](const std::vector<double>& pp, std::vector<double>& f) {
            std::vector<double> cc(static_cast<size_t>(Model::nc) + 1);
            Model::prepare(pp.data(), cc.data());
            Model::rhs(x.data(), u.data(), cc.data(), f.data());
          }, p, Model::nx, 1e-6), "jac_p");
  return worst;
}

// Along a DOPRI5 run without inputs: the central difference of E + U against the friction power at the middle.
template <class Model>
void check_energy_balance(const Case<Model>& k, const char* name) {
  std::vector<double> c(static_cast<size_t>(Model::nc) + 1);
  Model::prepare(k.p.data(), c.data());
  const std::vector<double> u(k.v.wheels.size(), 0.0);
  const omnigen::Rhs f = [&](double, const Vec& x, Vec& xdot) {
    xdot.resize(Model::nx);
    Model::rhs(x.data(), u.data(), c.data(), xdot.data());
  };
  const double h = 1e-3;
  std::vector<double> times;
  for (int s = 1; s <= 40; ++s)
    for (double d : {-h, 0.0, h}) times.push_back(0.1 * s + d);
  const double gx = 0.3, gy = -0.2, gz = 0.9, gn = std::sqrt(gx * gx + gy * gy + gz * gz);
  const std::vector<double> x0 = {1.2, -0.7, 0.9, gx / gn, gy / gn, gz / gn};
  omnigen::Dopri5Options opt;
  opt.rtol = 1e-12;
  opt.atol = Vec::Constant(Model::nx, 1e-14);
  const auto xs = omnigen::dopri5(f, 0, Eigen::Map<const Vec>(x0.data(), Model::nx), times, opt);
  auto total = [&](const Vec& x) {
    double E, U;
    Model::energy(x.data(), c.data(), &E);
    Model::potential_energy(x.data(), c.data(), &U);
    return E + U;
  };
  double worst = 0, peak = 0, body_peak = 0;
  for (size_t s = 0; s + 2 < xs.size(); s += 3) {
    const Vec& x = xs[s + 1];
    const ne::V3 omega(x(0), x(1), x(2)), gamma(x(3), x(4), x(5));
    const double fd = (total(xs[s + 2]) - total(xs[s])) / (2 * h);
    const double rate0 = ne::solve(k.v, omega, gamma, u).rate[0];
    const double body = body_friction(k.law, k.v, omega).power, power = body - k.c0 * rate0 * rate0;
    peak = std::max(peak, std::abs(power));
    body_peak = std::max(body_peak, std::abs(body));
    worst = std::max(worst, std::abs(fd - power));
  }
  MESSAGE(std::string(name) << ": peak friction power " << peak << " W (body " << body_peak << " W), worst |d(E + U)/dt - power| " << worst);
  // The central difference errs by h^2/6 |d^3(E + U)/dt^3| (~1e-6 of the power at these rates), the run's rtol
  // 1e-12 adds 1e-12 |E + U| / h; a body friction missing from the balance (or a wrong Q) misses by its share.
  CHECK(body_peak > 0.5 * peak);  // the body friction dominates the dissipation here
  CHECK(worst < 1e-5 * peak);
  CHECK(total(xs.back()) < total(xs.front()));
}

template <class Model>
void check_all(const Case<Model>& k, const char* name, unsigned seed) {
  const Worst w = check_pointwise(k, seed);
  MESSAGE(std::string(name) << ": rhs vs Newton-Euler " << w.rhs << ", reactions " << w.reactions << ", linear momentum " << w.balance
               << ", inverse dynamics " << w.inverse << "; the friction changes omegadot by up to " << w.friction_share << " (relative)");
  // Two formulations of the same equations in double precision: rounding (~1e-15); 1e-12 still catches any wrong
  // term of the friction, which changes omegadot by O(1) of itself here.
  CHECK(w.friction_share > 0.1);
  CHECK(w.rhs < 1e-12);
  CHECK(w.reactions < 1e-12);
  CHECK(w.balance < 1e-12);
  CHECK(w.inverse < 1e-12);
  // Jacobians at a slow state (the Coulomb laws in their smooth transition) and a fast one.
  const size_t n = k.v.wheels.size();
  double jw = 0;
  for (double s : {0.02, 2.0}) {
    const double gx = -0.4, gy = 0.5, gz = 0.7, gn = std::sqrt(gx * gx + gy * gy + gz * gz);
    const std::vector<double> x = {0.8 * s, -1.1 * s, 0.6 * s, gx / gn, gy / gn, gz / gn};
    std::vector<double> u(n);
    for (size_t i = 0; i < n; ++i) u[i] = 0.1 * (static_cast<double>(i) - 1);
    jw = std::max(jw, check_jacobians<Model>(k.p, x, u));
  }
  MESSAGE(std::string(name) << ": Jacobians vs central differences " << jw << " of the largest entry");
  check_energy_balance(k, name);
}

}  // namespace

TEST_CASE("sphere body friction: rhs, reactions, loads, Jacobians and the energy balance against Newton-Euler with the same forces") {
  check_all(case_of<b3::model>(b3::param_names, 3, true), "sphere_body_friction3 (inside)", 3);
  check_all(case_of<b4::model>(b4::param_names, 4, false), "sphere_body_friction4 (outside, 4 wheels)", 4);
}
