// The generated sphere header (generated/sphere_fig8b.hpp, Borisov Sec. 5, Fig. 8b):
//  - rhs, wheel rates, reactions, energies against the independent Newton-Euler model, with gravity switched on
//    through the parameters; jac_x against central differences;
//  - integrals along DOPRI5 runs: F0 = gamma^2 and E over 100 s without gravity, E + U with gravity, F1 drifting by
//    the 0.32 % of tests/data/reference/sphere_fig8b.json with the paper's s_i (I-hat and J-hat do not
//    commute) and conserved when they commute (isotropic I).
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "omnigen/integrate.hpp"
#include "sphere_fig8b.hpp"
#include "support/sphere_newton_euler.hpp"

namespace m = omnigen::models::sphere_fig8b;
using omnigen::Vec;

namespace {

// Parameters by name (J, I11, I22, I23, I33, m, r0, g).
std::vector<double> params(double g = 0, double mass = 0, double r0 = 0, double I22 = 0.05, double I23 = 0.006, double I33 = 0.04) {
  std::vector<double> p(m::default_params.begin(), m::default_params.end());
  auto set = [&](const char* name, double v) {
    for (int i = 0; i < m::np; ++i)
      if (std::string(m::param_names[static_cast<size_t>(i)]) == name) p[static_cast<size_t>(i)] = v;
  };
  set("g", g);
  set("m", mass);
  set("r0", r0);
  set("I22", I22);
  set("I23", I23);
  set("I33", I33);
  return p;
}

double param(const std::vector<double>& p, const char* name) {
  for (int i = 0; i < m::np; ++i)
    if (std::string(m::param_names[static_cast<size_t>(i)]) == name) return p[static_cast<size_t>(i)];
  return NAN;
}

// The Fig. 8b vehicle for the Newton-Euler model: massless wheels with axial inertia J, the platform carrying the
// rest of the total tensor I (about the centre), mass m with centre of mass (0, 0, r0).
ne::Vehicle fig8b(const std::vector<double>& p) {
  ne::Vehicle v;
  v.R = 0.2;
  v.g = param(p, "g");
  v.inside = true;
  const double J = param(p, "J"), mass = param(p, "m"), r0 = param(p, "r0");
  const double z = std::sqrt(3.0) / 20;
  v.wheels = {{{0.06, 0, 0.08}, {-0.8, 0, 0.6}, {0, 1, 0}, 0.1, 0, J, 0},
              {{-0.06, 0, 0.08}, {-0.8, 0, -0.6}, {0, 1, 0}, 0.1, 0, J, 0},
              {{0, 0.05, z}, {0, std::sqrt(3.0) / 2, -0.5}, {1, 0, 0}, 0.1, 0, J, 0}};
  ne::M3 I;
  I << param(p, "I11"), 0, 0, 0, param(p, "I22"), param(p, "I23"), 0, param(p, "I23"), param(p, "I33");
  for (const auto& w : v.wheels) I -= ne::wheel_inertia(w);
  v.m0 = mass;
  v.c0 = ne::V3(0, 0, r0);
  v.Ic = I - ne::point_inertia(mass, v.c0);
  return v;
}

struct Run {
  std::vector<double> c;
  std::vector<Vec> xs;
};

Run integrate(const std::vector<double>& p, const std::vector<double>& x0, double t_end, int samples, const std::vector<double>& u = {0, 0, 0}) {
  Run r;
  r.c.assign(static_cast<size_t>(m::nc) + 1, 0);
  m::prepare(p.data(), r.c.data());
  const omnigen::Rhs f = [&](double, const Vec& x, Vec& xdot) {
    xdot.resize(m::nx);
    m::rhs(x.data(), u.data(), r.c.data(), xdot.data());
  };
  std::vector<double> times;
  for (int k = 0; k <= samples; ++k) times.push_back(t_end * k / samples);
  omnigen::Dopri5Options opt;
  opt.rtol = 1e-12;
  opt.atol = Vec::Constant(m::nx, 1e-14);
  r.xs = omnigen::dopri5(f, 0, Eigen::Map<const Vec>(x0.data(), m::nx), times, opt);
  return r;
}

// max_t |F(t) - F(0)| / |F(0)| for integral k (0: F0, 1: F1, 2: E + U) and for E alone (k = 3).
double drift(const Run& r, int k) {
  auto value = [&](const Vec& x) {
    double F[3], E;
    m::integrals(x.data(), r.c.data(), F);
    m::energy(x.data(), r.c.data(), &E);
    return k < 3 ? F[k] : E;
  };
  const double v0 = value(r.xs.front());
  double worst = 0;
  for (const auto& x : r.xs) worst = std::max(worst, std::abs(value(x) - v0) / std::abs(v0));
  return worst;
}

// sphere_fig8b.json "initial".
const std::vector<double> kX0 = {0.7, -0.4, 1.1, 0.3, 0.4, 0.8660254037844386};

}  // namespace

TEST_CASE("sphere header: rhs, rates, reactions and energies equal the Newton-Euler model, with gravity") {
  std::mt19937_64 rng(85);
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  double worst = 0;
  for (int k = 0; k < 20; ++k) {
    const std::vector<double> p = params(9.81, U(0.5, 3), U(-0.1, 0.1), U(0.04, 0.06), U(-0.01, 0.01), U(0.03, 0.05));
    std::vector<double> c(static_cast<size_t>(m::nc) + 1);
    m::prepare(p.data(), c.data());
    const ne::V3 omega(U(-2, 2), U(-2, 2), U(-2, 2)), gamma = ne::V3(U(-1, 1), U(-1, 1), U(-1, 1)).normalized();
    const std::vector<double> tau = {U(-0.1, 0.1), U(-0.1, 0.1), U(-0.1, 0.1)};
    const ne::Result ref = ne::solve(fig8b(p), omega, gamma, tau);
    const double x[6] = {omega(0), omega(1), omega(2), gamma(0), gamma(1), gamma(2)};
    double f[6], rates[3], lam[3], E, Upot;
    m::rhs(x, tau.data(), c.data(), f);
    m::wheel_rates(x, c.data(), rates);
    m::reactions(x, tau.data(), c.data(), lam);
    m::energy(x, c.data(), &E);
    m::potential_energy(x, c.data(), &Upot);
    const ne::V3 gdot = gamma.cross(omega);
    for (int a = 0; a < 3; ++a) {
      worst = std::max(worst, std::abs(f[a] - ref.omegadot(a)) / std::max(1.0, ref.omegadot.norm()));
      worst = std::max(worst, std::abs(f[3 + a] - gdot(a)));
      worst = std::max(worst, std::abs(rates[a] - ref.rate[static_cast<size_t>(a)]) / std::max(1.0, std::abs(ref.rate[static_cast<size_t>(a)])));
      worst = std::max(worst, std::abs(lam[a] - ref.lambda[static_cast<size_t>(a)]) / std::max(1.0, std::abs(ref.lambda[static_cast<size_t>(a)])));
    }
    worst = std::max(worst, std::abs(E - ref.kinetic) / ref.kinetic);
    worst = std::max(worst, std::abs(Upot - ref.potential) / std::max(1.0, std::abs(ref.potential)));
    // jac_x against central differences of rhs.
    double J[36];
    m::jac_x(x, tau.data(), c.data(), J);
    for (int j = 0; j < 6; ++j) {
      double xp[6], xm[6], fp[6], fm[6];
      std::copy(x, x + 6, xp);
      std::copy(x, x + 6, xm);
      xp[j] += 1e-6;
      xm[j] -= 1e-6;
      m::rhs(xp, tau.data(), c.data(), fp);
      m::rhs(xm, tau.data(), c.data(), fm);
      for (int i = 0; i < 6; ++i) CHECK(J[i * 6 + j] == doctest::Approx((fp[i] - fm[i]) / 2e-6).epsilon(1e-7).scale(1));
    }
  }
  MESSAGE("sphere_fig8b header vs Newton-Euler, 20 states with gravity: worst relative difference " << worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("sphere header: F0 and E conserved over 100 s without gravity, F1 drifts 0.32 % (Fig. 8b, paper's s_i)") {
  const Run r = integrate(params(), kX0, 100, 2000);
  const double dF0 = drift(r, 0), dE = drift(r, 3);
  const Run r50 = integrate(params(), kX0, 50, 5000);
  const double dF1 = drift(r50, 1);
  MESSAGE("100 s: F0 " << dF0 << ", E " << dE << "; 50 s: F1 " << dF1);
  CHECK(dF0 < 1e-10);
  CHECK(dE < 1e-10);
  // sphere_fig8b.json, eq52_s_paper_definition.F1_rel = 0.0031602263087257133 (max over 50 s, sampled every 0.01 s).
  CHECK(dF1 == doctest::Approx(0.0031602263087257133).epsilon(1e-4));
}

TEST_CASE("sphere header: F1 is conserved when I-hat and J-hat commute (isotropic I: [I, N] = 0)") {
  const Run r = integrate(params(0, 0, 0, 0.06, 0, 0.06), kX0, 100, 2000);
  const double dF1 = drift(r, 1), dE = drift(r, 3);
  MESSAGE("isotropic I, 100 s: F1 " << dF1 << ", E " << dE);
  CHECK(dF1 < 1e-10);
  CHECK(dE < 1e-10);
}

TEST_CASE("sphere header: E + U conserved with gravity (centre of mass below the centre)") {
  const Run r = integrate(params(9.81, 2.0, -0.05), kX0, 20, 2000);
  const double dEU = drift(r, 2), dF0 = drift(r, 0), dE = drift(r, 3);
  MESSAGE("gravity, 20 s: E + U " << dEU << " (E alone " << dE << "), F0 " << dF0);
  CHECK(dEU < 1e-10);
  CHECK(dF0 < 1e-10);
  CHECK(dE > 1e-3);  // energy is exchanged with the potential: the test can fail
}

#include "sphere_quat.hpp"

TEST_CASE("sphere header with the orientation quaternion: |q| = 1 and gamma = R(q)^T e_z along the motion, same (omega, gamma)") {
  namespace mq = omnigen::models::sphere_quat;
  static_assert(mq::nx == 10);
  CHECK(std::string(mq::state_names[6]) == "q0");
  const std::vector<double> p = params(9.81, 2.0, -0.05);
  std::vector<double> c(static_cast<size_t>(mq::nc) + 1), ca(static_cast<size_t>(m::nc) + 1);
  mq::prepare(p.data(), c.data());
  m::prepare(p.data(), ca.data());
  // q turning the initial gamma onto the world vertical: axis gamma x e_z, angle acos(gamma3).
  const ne::V3 g0(kX0[3], kX0[4], kX0[5]), axis = g0.cross(ne::V3::UnitZ()).normalized();
  const double th = std::acos(g0(2));
  std::vector<double> x0(kX0);
  x0.insert(x0.end(), {std::cos(th / 2), std::sin(th / 2) * axis(0), std::sin(th / 2) * axis(1), std::sin(th / 2) * axis(2)});
  const std::vector<double> u = {0.02, -0.01, 0.015};
  const omnigen::Rhs f = [&](double, const Vec& x, Vec& xdot) {
    xdot.resize(mq::nx);
    mq::rhs(x.data(), u.data(), c.data(), xdot.data());
  };
  const omnigen::Rhs fa = [&](double, const Vec& x, Vec& xdot) {
    xdot.resize(m::nx);
    m::rhs(x.data(), u.data(), ca.data(), xdot.data());
  };
  std::vector<double> times;
  for (int k = 0; k <= 200; ++k) times.push_back(0.05 * k);
  omnigen::Dopri5Options opt;
  opt.rtol = 1e-12;
  opt.atol = Vec::Constant(mq::nx, 1e-14);
  const auto xs = omnigen::dopri5(f, 0, Eigen::Map<const Vec>(x0.data(), mq::nx), times, opt);
  opt.atol = Vec::Constant(m::nx, 1e-14);
  const auto ys = omnigen::dopri5(fa, 0, Eigen::Map<const Vec>(kX0.data(), m::nx), times, opt);
  double dq = 0, dg = 0, dsame = 0;
  for (size_t k = 0; k < xs.size(); ++k) {
    const Vec& x = xs[k];
    const double q0 = x(6), q1 = x(7), q2 = x(8), q3 = x(9);
    dq = std::max(dq, std::abs(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3 - 1));
    const ne::V3 up(2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), 1 - 2 * (q1 * q1 + q2 * q2));  // R(q)^T e_z
    dg = std::max(dg, (up - ne::V3(x(3), x(4), x(5))).norm());
    dsame = std::max(dsame, (x.head(6) - ys[k]).norm());
  }
  MESSAGE("quaternion, 10 s with gravity and torques: |q| - 1 " << dq << ", |R(q)^T e_z - gamma| " << dg << ", (omega, gamma) vs sphere_fig8b " << dsame);
  CHECK(dq < 1e-10);
  CHECK(dg < 1e-9);
  CHECK(dsame < 1e-9);  // two DOPRI5 runs with rtol 1e-12 and different step sequences (10 vs 6 states)
}

// ---- random layouts with every number a parameter (tests/data/sphere_random{3,4}.yaml, sphere_symbolic.yaml) ----
// Their wheel vectors and constraint coefficients are prepared constants of the header; the Newton-Euler model gets
// the geometry from the parameter values by the spec's own definitions (axle normalised, roller axis
// cos(gam) drive + sin(gam) axle with drive = axle x up, up = -sigma r / |r|).
#include <ceres/jet.h>

#include "sphere_random3.hpp"
#include "sphere_random4.hpp"
#include "sphere_symbolic.hpp"

// A sphere header's namespace as a type (the routines these tests call).
#define SPHERE_MODEL(NS)                                                                                                 \
  struct NS##_type {                                                                                                   \
    static constexpr int nx = omnigen::models::NS::nx, nu = omnigen::models::NS::nu, np = omnigen::models::NS::np,     \
                         nc = omnigen::models::NS::nc, nw = omnigen::models::NS::nw;                                   \
    static constexpr const auto& param_names = omnigen::models::NS::param_names;                                       \
    static constexpr const auto& default_params = omnigen::models::NS::default_params;                                 \
    template <class T> static void prepare(const T* p, T* c) { omnigen::models::NS::prepare(p, c); }                   \
    template <class T> static void rhs(const T* x, const T* u, const T* c, T* f) { omnigen::models::NS::rhs(x, u, c, f); } \
    static void wheel_rates(const double* x, const double* c, double* r) { omnigen::models::NS::wheel_rates(x, c, r); } \
    static void reactions(const double* x, const double* u, const double* c, double* l) {                              \
      omnigen::models::NS::reactions(x, u, c, l);                                                                      \
    }                                                                                                                  \
    static void energy(const double* x, const double* c, double* E) { omnigen::models::NS::energy(x, c, E); }          \
    static void jac_p(const double* x, const double* u, const double* p, const double* c, double* J) {                 \
      omnigen::models::NS::jac_p(x, u, p, c, J);                                                                       \
    }                                                                                                                  \
  }
SPHERE_MODEL(sphere_random3);
SPHERE_MODEL(sphere_random4);
SPHERE_MODEL(sphere_symbolic);
namespace {

template <class M>
double pv(const std::vector<double>& p, const std::string& name) {
  for (int i = 0; i < M::np; ++i)
    if (name == M::param_names[static_cast<size_t>(i)]) return p[static_cast<size_t>(i)];
  FAIL("no parameter " << name);
  return NAN;
}

template <class M>
ne::Vehicle random_layout(const std::vector<double>& p, bool inside) {
  ne::Vehicle v;
  v.R = pv<M>(p, "R");
  v.g = pv<M>(p, "g");
  v.inside = inside;
  const double sigma = inside ? 1 : -1, h = pv<M>(p, "h");
  for (int i = 0; i < M::nw; ++i) {
    const std::string k = std::to_string(i);
    ne::Wheel w;
    w.r = ne::V3(pv<M>(p, "x" + k), pv<M>(p, "y" + k), pv<M>(p, "z" + k));
    w.n = ne::V3(pv<M>(p, "ax" + k), pv<M>(p, "ay" + k), pv<M>(p, "az" + k)).normalized();
    const ne::V3 up = -sigma * w.r.normalized(), drive = w.n.cross(up);
    const double gam = pv<M>(p, "gam" + k);
    w.alpha = std::cos(gam) * drive + std::sin(gam) * w.n;
    w.h = h;
    w.m = pv<M>(p, "mw" + k);
    w.J = pv<M>(p, "Ia" + k);
    w.Jt = pv<M>(p, "Id" + k);
    v.wheels.push_back(w);
  }
  v.m0 = pv<M>(p, "m");
  v.c0 = ne::V3(pv<M>(p, "cx"), pv<M>(p, "cy"), pv<M>(p, "cz"));
  v.Ic << pv<M>(p, "I11"), pv<M>(p, "I12"), pv<M>(p, "I13"), pv<M>(p, "I12"), pv<M>(p, "I22"), pv<M>(p, "I23"), pv<M>(p, "I13"),
      pv<M>(p, "I23"), pv<M>(p, "I33");
  return v;
}

// The Fig. 8b layout of sphere_symbolic.yaml (vehicle totals, massless wheels with axial inertia J).
template <class M>
ne::Vehicle symbolic_layout(const std::vector<double>& p) {
  ne::Vehicle v;
  v.R = pv<M>(p, "R");
  v.g = pv<M>(p, "g");
  v.inside = true;
  const double J = pv<M>(p, "J"), h = pv<M>(p, "h");
  for (int i = 1; i <= 3; ++i) {
    const std::string k = std::to_string(i);
    ne::Wheel w;
    w.r = ne::V3(pv<M>(p, "x" + k), pv<M>(p, "y" + k), pv<M>(p, "z" + k));
    w.n = i < 3 ? ne::V3(-w.r(2), 0, w.r(0)).normalized() : ne::V3(0, w.r(2), -w.r(1)).normalized();
    w.alpha = i < 3 ? ne::V3(0, 1, 0) : ne::V3(1, 0, 0);
    w.h = h;
    w.m = 0;
    w.J = J;
    w.Jt = 0;
    v.wheels.push_back(w);
  }
  ne::M3 I;
  I << pv<M>(p, "I11"), 0, 0, 0, pv<M>(p, "I22"), pv<M>(p, "I23"), 0, pv<M>(p, "I23"), pv<M>(p, "I33");
  for (const auto& w : v.wheels) I -= ne::wheel_inertia(w);
  v.m0 = pv<M>(p, "m");
  v.c0 = ne::V3(0, 0, pv<M>(p, "r0"));
  v.Ic = I - ne::point_inertia(v.m0, v.c0);
  return v;
}

// rhs, wheel rates, reactions and energy against Newton-Euler; jac_p against central differences of prepare + rhs.
template <class M, class Layout>
void check_against_newton_euler(const char* name, Layout layout, unsigned seed) {
  std::mt19937_64 rng(seed);
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const std::vector<double> p(M::default_params.begin(), M::default_params.end());
  const ne::Vehicle v = layout(p);
  std::vector<double> c(static_cast<size_t>(M::nc) + 1);
  M::prepare(p.data(), c.data());
  double worst = 0, worst_jp = 0;
  for (int k = 0; k < 10; ++k) {
    const ne::V3 omega(U(-2, 2), U(-2, 2), U(-2, 2)), gamma = ne::V3(U(-1, 1), U(-1, 1), U(-1, 1)).normalized();
    std::vector<double> tau(static_cast<size_t>(M::nu));
    for (auto& t : tau) t = U(-0.1, 0.1);
    const ne::Result ref = ne::solve(v, omega, gamma, tau);
    const double x[6] = {omega(0), omega(1), omega(2), gamma(0), gamma(1), gamma(2)};
    double f[6], E;
    std::vector<double> rates(static_cast<size_t>(M::nw)), lam(static_cast<size_t>(M::nw));
    M::rhs(x, tau.data(), c.data(), f);
    M::wheel_rates(x, c.data(), rates.data());
    M::reactions(x, tau.data(), c.data(), lam.data());
    M::energy(x, c.data(), &E);
    for (int a = 0; a < 3; ++a) worst = std::max(worst, std::abs(f[a] - ref.omegadot(a)) / std::max(1.0, ref.omegadot.norm()));
    for (size_t i = 0; i < rates.size(); ++i) {
      worst = std::max(worst, std::abs(rates[i] - ref.rate[i]) / std::max(1.0, std::abs(ref.rate[i])));
      worst = std::max(worst, std::abs(lam[i] - ref.lambda[i]) / std::max(1.0, std::abs(ref.lambda[i])));
    }
    worst = std::max(worst, std::abs(E - ref.kinetic) / ref.kinetic);
    // jac_p against exact forward-mode derivatives: ceres::Jet through prepare + rhs, one parameter at a time.
    std::vector<double> J(static_cast<size_t>(6 * M::np));
    M::jac_p(x, tau.data(), p.data(), c.data(), J.data());
    using Jet = ceres::Jet<double, 1>;
    std::vector<Jet> pj(p.size()), cj(c.size()), xj(6), uj(tau.size()), fj(6);
    for (int i = 0; i < 6; ++i) xj[static_cast<size_t>(i)] = Jet(x[i]);
    for (size_t i = 0; i < tau.size(); ++i) uj[i] = Jet(tau[i]);
    for (int j = 0; j < M::np; ++j) {
      for (size_t i = 0; i < p.size(); ++i) pj[i] = Jet(p[i]);
      pj[static_cast<size_t>(j)] = Jet(p[static_cast<size_t>(j)], 0);
      M::prepare(pj.data(), cj.data());
      M::rhs(xj.data(), uj.data(), cj.data(), fj.data());
      for (int i = 0; i < 6; ++i) {
        const double exact = fj[static_cast<size_t>(i)].v[0], an = J[static_cast<size_t>(i * M::np + j)];
        worst_jp = std::max(worst_jp, std::abs(exact - an) / std::max(1.0, std::abs(exact)));
      }
    }
  }
  MESSAGE(std::string(name) << " vs Newton-Euler, 10 states: worst relative difference " << worst << "; jac_p vs ceres::Jet " << worst_jp);
  CHECK(worst < 1e-11);
  // The same derivative by two routes (chain rule through the prepared constants vs forward mode): rounding only.
  CHECK(worst_jp < 1e-10);
}

}  // namespace

TEST_CASE("sphere headers with every number a parameter equal the Newton-Euler model (random layouts, inside and outside)") {
  check_against_newton_euler<sphere_random3_type>("sphere_random3 (inside)", [](const std::vector<double>& p) {
    return random_layout<sphere_random3_type>(p, true);
  }, 3);
  check_against_newton_euler<sphere_random4_type>("sphere_random4 (outside)", [](const std::vector<double>& p) {
    return random_layout<sphere_random4_type>(p, false);
  }, 4);
  check_against_newton_euler<sphere_symbolic_type>("sphere_symbolic", symbolic_layout<sphere_symbolic_type>, 5);
}
