// The emitted formalisms against each other and against the papers' closed forms and reference numbers:
//  - Chaplygin and quasi-velocity headers: same accelerations at random states (1e-12) and the same trajectories
//    over 10 s (1e-9), random layouts n = 3..8;
//  - zeidis2019 exact model (both formalisms) from rest under torques (102) against the first-principles
//    reference snapshots of tests/data/reference/zz_fig4_exact_102.json (1e-8);
//  - the pseudo-inverse Lagrange-II model: the centre of mass stays on the circle of Zeidis Eq. (98), snapshots
//    of zz_fig5_approx_102.json;
//  - pseudo-inverse with nonholonomic terms equals the exact model when M1 + M2 = M3 + M4 (Eq. 68), and not otherwise.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "contact3.hpp"
#include "contact3_chaplygin.hpp"
#include "contact4.hpp"
#include "contact4_chaplygin.hpp"
#include "random3.hpp"
#include "random3_chaplygin.hpp"
#include "random4.hpp"
#include "random4_chaplygin.hpp"
#include "random5.hpp"
#include "random5_chaplygin.hpp"
#include "random6.hpp"
#include "random6_chaplygin.hpp"
#include "random7.hpp"
#include "random7_chaplygin.hpp"
#include "random8.hpp"
#include "random8_chaplygin.hpp"
#include "support/rk4.hpp"
#include "zeidis2019.hpp"
#include "zeidis2019_chaplygin.hpp"
#include "zeidis2019_pinv.hpp"
#include "zeidis2019_pinv_nh.hpp"

namespace {

using omnigen::test::rk4;

// A generated model as plain functions over std::vector<double>, prepared at its default parameters.
struct Runner {
  int nx, nu, nw;
  std::vector<double> c;
  std::vector<std::string> states, wheels;
  std::function<void(const double*, const double*, const double*, double*)> rhs;
  std::function<void(const double*, const double*, double*)> rates;
  std::function<void(const double*, const double*, double*)> body;  // chaplygin-type only: P qdot
};

#define OMNIGEN_RUNNER(NS, BODY)                                                                          \
  [] {                                                                                                    \
    namespace m = omnigen::models::NS;                                                                    \
    Runner r{m::nx, m::nu, m::nw, std::vector<double>(m::nc + 1), {}, {}, {}, {}, {}};                     \
    m::prepare(m::default_params.data(), r.c.data());                                                      \
    r.states.assign(m::state_names.begin(), m::state_names.end());                                        \
    r.wheels.assign(m::wheel_names.begin(), m::wheel_names.end());                                        \
    r.rhs = [](const double* x, const double* u, const double* c, double* f) { m::rhs(x, u, c, f); };     \
    r.rates = [](const double* x, const double* c, double* w) { m::wheel_rates(x, c, w); };               \
    BODY;                                                                                                 \
    return r;                                                                                             \
  }()
#define WITH_BODY(NS) r.body = [](const double* x, const double* c, double* z) { omnigen::models::NS::body_velocity(x, c, z); }

// Chaplygin state (x, y, phi, independent rates) from a quasi state (x, y, phi, v1, v2, omega).
std::vector<double> to_chaplygin(const Runner& quasi, const Runner& ch, const std::vector<double>& xq) {
  std::vector<double> w(static_cast<size_t>(quasi.nw));
  quasi.rates(xq.data(), quasi.c.data(), w.data());
  std::vector<double> xc = {xq[0], xq[1], xq[2]};
  for (int k = 3; k < ch.nx; ++k)
    for (int j = 0; j < quasi.nw; ++j)
      if (ch.states[static_cast<size_t>(k)] == "rate_" + quasi.wheels[static_cast<size_t>(j)]) xc.push_back(w[static_cast<size_t>(j)]);
  REQUIRE(static_cast<int>(xc.size()) == ch.nx);
  return xc;
}

std::vector<double> body_of(const Runner& ch, const std::vector<double>& x) {
  std::vector<double> z(3);
  ch.body(x.data(), ch.c.data(), z.data());
  return z;
}

void check_pair(const Runner& q, const Runner& ch, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> xq = {U(rng), U(rng), 3 * U(rng), U(rng), U(rng), U(rng)}, u(static_cast<size_t>(q.nu));
    for (auto& t : u) t = 0.2 * U(rng);
    const std::vector<double> xc = to_chaplygin(q, ch, xq);
    std::vector<double> fq(6), fc(static_cast<size_t>(ch.nx));
    q.rhs(xq.data(), u.data(), q.c.data(), fq.data());
    ch.rhs(xc.data(), u.data(), ch.c.data(), fc.data());
    // zdot of the Chaplygin model is P qddot: body_velocity is linear in the rates, so feed it qddot.
    std::vector<double> qdd_state = {0, 0, 0};
    qdd_state.insert(qdd_state.end(), fc.begin() + 3, fc.end());
    const std::vector<double> zdot = body_of(ch, qdd_state);
    double scale = 1;
    for (double v : fq) scale = std::max(scale, std::abs(v));
    for (int i = 0; i < 3; ++i) {
      CHECK(std::abs(fq[static_cast<size_t>(i)] - fc[static_cast<size_t>(i)]) <= 1e-12 * scale);
      CHECK(std::abs(fq[static_cast<size_t>(3 + i)] - zdot[static_cast<size_t>(i)]) <= 1e-12 * scale);
    }
  }
  // Trajectories over 10 s with the same fixed-step RK4 (h = 1e-3; per-step error ~h^5 |x^(5)| ~ 1e-15 at these
  // speeds, so the 1e-9 tolerance measures the models, not the integrator).
  std::vector<double> xq = {0.1, -0.2, 0.3, 0.4, -0.3, 0.8}, u(static_cast<size_t>(q.nu));
  for (size_t i = 0; i < u.size(); ++i) u[i] = 0.02 * (static_cast<double>(i % 3) - 1.0);
  std::vector<double> xc = to_chaplygin(q, ch, xq);
  rk4([&](const double* x, double* f) { q.rhs(x, u.data(), q.c.data(), f); }, xq, 1e-3, 10000);
  rk4([&](const double* x, double* f) { ch.rhs(x, u.data(), ch.c.data(), f); }, xc, 1e-3, 10000);
  const std::vector<double> z = body_of(ch, xc);
  for (int i = 0; i < 3; ++i) CHECK(std::abs(xq[static_cast<size_t>(i)] - xc[static_cast<size_t>(i)]) <= 1e-9);
  for (int i = 0; i < 3; ++i) CHECK(std::abs(xq[static_cast<size_t>(3 + i)] - z[static_cast<size_t>(i)]) <= 1e-9);
}

// Zeidis torques (102), wheel order fl, fr, rl, rr.
const std::vector<double> kTorques102 = {0.05, 0.25, -0.05, 0.2};

}  // namespace

TEST_CASE("Chaplygin and quasi-velocity headers agree: accelerations and 10 s trajectories, n = 3..8") {
  check_pair(OMNIGEN_RUNNER(random3, ), OMNIGEN_RUNNER(random3_chaplygin, WITH_BODY(random3_chaplygin)), 3);
  check_pair(OMNIGEN_RUNNER(random4, ), OMNIGEN_RUNNER(random4_chaplygin, WITH_BODY(random4_chaplygin)), 4);
  check_pair(OMNIGEN_RUNNER(random5, ), OMNIGEN_RUNNER(random5_chaplygin, WITH_BODY(random5_chaplygin)), 5);
  check_pair(OMNIGEN_RUNNER(random6, ), OMNIGEN_RUNNER(random6_chaplygin, WITH_BODY(random6_chaplygin)), 6);
  check_pair(OMNIGEN_RUNNER(random7, ), OMNIGEN_RUNNER(random7_chaplygin, WITH_BODY(random7_chaplygin)), 7);
  check_pair(OMNIGEN_RUNNER(random8, ), OMNIGEN_RUNNER(random8_chaplygin, WITH_BODY(random8_chaplygin)), 8);
  check_pair(OMNIGEN_RUNNER(zeidis2019, ), OMNIGEN_RUNNER(zeidis2019_chaplygin, WITH_BODY(zeidis2019_chaplygin)), 9);
}

TEST_CASE("zeidis2019 exact model from rest under torques (102) matches the first-principles reference") {
  // tests/data/reference/zz_fig4_exact_102.json, snapshots_tight_tolerance (DOP853, rtol 1e-12).
  struct Snap { double t, x, y, psi; };
  const Snap ref[] = {{1, 0.22617725672576994, 0.361243098586712, 7.248244314155018},
                      {2, -0.00718204375143122, 0.23034653308929715, 28.992977256620076}};
  const Runner q = OMNIGEN_RUNNER(zeidis2019, );
  const Runner ch = OMNIGEN_RUNNER(zeidis2019_chaplygin, WITH_BODY(zeidis2019_chaplygin));
  std::vector<double> xq(6, 0.0), xc(6, 0.0);
  double t = 0;
  // h = 1e-5: psi' reaches 29 rad/s at 2 s, h psi' = 3e-4, RK4 global error ~1e-13.
  for (const Snap& s : ref) {
    const long steps = std::lround((s.t - t) / 1e-5);
    rk4([&](const double* x, double* f) { q.rhs(x, kTorques102.data(), q.c.data(), f); }, xq, 1e-5, steps);
    rk4([&](const double* x, double* f) { ch.rhs(x, kTorques102.data(), ch.c.data(), f); }, xc, 1e-5, steps);
    t = s.t;
    INFO("t = ", s.t);
    for (const auto* x : {&xq, &xc}) {
      CHECK(std::abs((*x)[0] - s.x) <= 1e-8);
      CHECK(std::abs((*x)[1] - s.y) <= 1e-8);
      CHECK(std::abs((*x)[2] - s.psi) <= 1e-8 * s.psi);
    }
  }
}

TEST_CASE("pseudo-inverse Lagrange-II model: the centre of mass moves on the circle of Zeidis Eq. (98)") {
  // Circle centre and radius from zz_fig5_approx_102.json (closed form (97)-(98)); snapshots at t = 1, 2 s.
  const double cx = 0.012542222222222218, cy = 0.11288, radius = 0.11357465271032795;
  const Runner pl = OMNIGEN_RUNNER(zeidis2019_pinv, WITH_BODY(zeidis2019_pinv));
  std::vector<double> x(7, 0.0);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    rk4([&](const double* s, double* f) { pl.rhs(s, kTorques102.data(), pl.c.data(), f); }, x, 1e-5, 1000);
    worst = std::max(worst, std::abs(std::hypot(x[0] - cx, x[1] - cy) - radius));
    if (k == 99) {
      CHECK(std::abs(x[0] - 0.09819775185766949) <= 1e-8);
      CHECK(std::abs(x[1] - 0.038298956958680554) <= 1e-8);
      CHECK(std::abs(x[2] - 7.248244314155018) <= 1e-8 * 7.25);
    }
  }
  CHECK(worst <= 1e-9);
  CHECK(std::abs(x[0] - -0.052333397300475586) <= 1e-8);
  CHECK(std::abs(x[1] - 0.20610207748076861) <= 1e-8);
  // The wheel rates grow linearly: phi_i'(2) = 2 (K^-1 M)_i (reference wheel_rates_linear).
  CHECK(std::abs(x[4] - 2 * 176.0698408607693) <= 1e-7 * 352);
}

TEST_CASE("pseudo-inverse with nonholonomic terms equals the exact model iff M1 + M2 = M3 + M4 (Eq. 68)") {
  const Runner ex = OMNIGEN_RUNNER(zeidis2019_chaplygin, WITH_BODY(zeidis2019_chaplygin));
  const Runner nh = OMNIGEN_RUNNER(zeidis2019_pinv_nh, WITH_BODY(zeidis2019_pinv_nh));
  auto run = [](const Runner& r, const std::vector<double>& u) {
    std::vector<double> x(static_cast<size_t>(r.nx), 0.0);
    rk4([&](const double* s, double* f) { r.rhs(s, u.data(), r.c.data(), f); }, x, 1e-5, 200000);
    return x;
  };
  const std::vector<double> balanced = {0.05, 0.25, 0.1, 0.2};  // 0.30 = 0.30
  const auto a = run(ex, balanced), b = run(nh, balanced);
  for (int i = 0; i < 3; ++i) CHECK(std::abs(a[static_cast<size_t>(i)] - b[static_cast<size_t>(i)]) <= 1e-9 * (1 + std::abs(a[static_cast<size_t>(i)])));
  // Balanced torques keep the compatibility (30): the approximate wheel rates are the exact ones.
  std::vector<double> wa(4), wb(4);
  ex.rates(a.data(), ex.c.data(), wa.data());
  nh.rates(b.data(), nh.c.data(), wb.data());
  for (int i = 0; i < 4; ++i) CHECK(std::abs(wa[static_cast<size_t>(i)] - wb[static_cast<size_t>(i)]) <= 1e-9 * (1 + std::abs(wa[static_cast<size_t>(i)])));
  // Unbalanced torques (102), 0.30 != 0.15: the approximate wheel rates violate (30), phi1'+phi2' != phi3'+phi4'
  // (the wheels would slip), and differ from the exact ones ...
  const auto c = run(ex, kTorques102), d = run(nh, kTorques102);
  ex.rates(c.data(), ex.c.data(), wa.data());
  nh.rates(d.data(), nh.c.data(), wb.data());
  CHECK(std::abs(wb[0] + wb[1] - wb[2] - wb[3]) > 1.0);
  CHECK(std::abs(wa[0] + wa[1] - wa[2] - wa[3]) <= 1e-9 * std::abs(wa[0]));
  CHECK(std::abs(wa[3] - wb[3]) > 1.0);
  // ... yet the body moves exactly as in the exact model (a finding, not in the paper): the torque and rate
  // components along (1, 1, -1, -1), the null space of B^T, drive only the wheels (Eq. 69), B^+ and G = B^T
  // annihilate them, and the terms (53)-(54) contain only phi2'+phi3', phi1'+phi4' and psi', blind to them too.
  for (int i = 0; i < 3; ++i) CHECK(std::abs(c[static_cast<size_t>(i)] - d[static_cast<size_t>(i)]) <= 1e-9 * (1 + std::abs(c[static_cast<size_t>(i)])));
  // The Lagrange-II model, without those terms, moves differently (the circle of Eq. 98 instead of a spiral).
  const Runner pl = OMNIGEN_RUNNER(zeidis2019_pinv, WITH_BODY(zeidis2019_pinv));
  const auto e = run(pl, kTorques102);
  CHECK(std::hypot(c[0] - e[0], c[1] - e[1]) > 1e-2);
  // psi is the same in all three for any torques (docs/findings.md: (45) = (67)).
  CHECK(std::abs(c[2] - e[2]) <= 1e-9 * std::abs(c[2]));
}

// ---- reactions and inverse dynamics of the Chaplygin header (issue 18) ----
namespace {

struct Dynamics {
  std::function<void(const double*, const double*, const double*, double*)> reactions, inverse_dynamics;
};
#define OMNIGEN_DYNAMICS(NS)                                                                                                 \
  Dynamics {                                                                                                                 \
    [](const double* x, const double* u, const double* c, double* l) { omnigen::models::NS::reactions(x, u, c, l); },        \
        [](const double* x, const double* a, const double* c, double* u) { omnigen::models::NS::inverse_dynamics(x, a, c, u); } \
  }

// At random states and torques: the Chaplygin reactions equal the quasi-velocity header's (which the first-principles
// model checks in test_generated_models); for random body accelerations zdot, the Chaplygin torques for
// qddot = B_I zdot equal the quasi header's minimum-norm torques, and the Chaplygin rhs returns that qddot.
void check_dynamics(const Runner& q, const Dynamics& dq, const Runner& ch, const Dynamics& dc, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  double worst_l = 0, worst_u = 0, worst_a = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> xq = {U(rng), U(rng), 3 * U(rng), U(rng), U(rng), U(rng)}, u(static_cast<size_t>(q.nu));
    for (auto& t : u) t = 0.2 * U(rng);
    const std::vector<double> xc = to_chaplygin(q, ch, xq);
    std::vector<double> lq(static_cast<size_t>(q.nw)), lc(static_cast<size_t>(ch.nw));
    dq.reactions(xq.data(), u.data(), q.c.data(), lq.data());
    dc.reactions(xc.data(), u.data(), ch.c.data(), lc.data());
    double scale = 1;
    for (double v : lq) scale = std::max(scale, std::abs(v));
    for (size_t i = 0; i < lq.size(); ++i) worst_l = std::max(worst_l, std::abs(lq[i] - lc[i]) / scale);

    const std::vector<double> zdot = {U(rng), U(rng), 2 * U(rng)};
    std::vector<double> tq(static_cast<size_t>(q.nu)), tc(static_cast<size_t>(ch.nu));
    dq.inverse_dynamics(xq.data(), zdot.data(), q.c.data(), tq.data());
    const std::vector<double> acc_state = to_chaplygin(q, ch, {0, 0, 0, zdot[0], zdot[1], zdot[2]});
    const std::vector<double> qdd(acc_state.begin() + 3, acc_state.end());
    dc.inverse_dynamics(xc.data(), qdd.data(), ch.c.data(), tc.data());
    double tscale = 1;
    for (double v : tq) tscale = std::max(tscale, std::abs(v));
    for (size_t i = 0; i < tq.size(); ++i) worst_u = std::max(worst_u, std::abs(tq[i] - tc[i]) / tscale);
    std::vector<double> f(static_cast<size_t>(ch.nx));
    ch.rhs(xc.data(), tc.data(), ch.c.data(), f.data());
    for (size_t k = 0; k < qdd.size(); ++k) worst_a = std::max(worst_a, std::abs(f[3 + k] - qdd[k]) / std::max(1.0, std::abs(qdd[k])));
  }
  MESSAGE("n = " << q.nw << ": Chaplygin vs quasi reactions " << worst_l << ", inverse-dynamics torques " << worst_u
                 << "; rhs(inverse_dynamics) vs qddot " << worst_a);
  // Both are the same rational functions of the parameters evaluated along different elimination paths: rounding.
  CHECK(worst_l < 1e-12);
  CHECK(worst_u < 1e-12);
  CHECK(worst_a < 1e-12);
}

}  // namespace

TEST_CASE("Chaplygin header: reactions and inverse dynamics equal the quasi-velocity header's, n = 3..8") {
  check_dynamics(OMNIGEN_RUNNER(random3, ), OMNIGEN_DYNAMICS(random3), OMNIGEN_RUNNER(random3_chaplygin, ), OMNIGEN_DYNAMICS(random3_chaplygin), 31);
  check_dynamics(OMNIGEN_RUNNER(random4, ), OMNIGEN_DYNAMICS(random4), OMNIGEN_RUNNER(random4_chaplygin, ), OMNIGEN_DYNAMICS(random4_chaplygin), 41);
  check_dynamics(OMNIGEN_RUNNER(random5, ), OMNIGEN_DYNAMICS(random5), OMNIGEN_RUNNER(random5_chaplygin, ), OMNIGEN_DYNAMICS(random5_chaplygin), 51);
  check_dynamics(OMNIGEN_RUNNER(random6, ), OMNIGEN_DYNAMICS(random6), OMNIGEN_RUNNER(random6_chaplygin, ), OMNIGEN_DYNAMICS(random6_chaplygin), 61);
  check_dynamics(OMNIGEN_RUNNER(random7, ), OMNIGEN_DYNAMICS(random7), OMNIGEN_RUNNER(random7_chaplygin, ), OMNIGEN_DYNAMICS(random7_chaplygin), 71);
  check_dynamics(OMNIGEN_RUNNER(random8, ), OMNIGEN_DYNAMICS(random8), OMNIGEN_RUNNER(random8_chaplygin, ), OMNIGEN_DYNAMICS(random8_chaplygin), 81);
  check_dynamics(OMNIGEN_RUNNER(zeidis2019, ), OMNIGEN_DYNAMICS(zeidis2019), OMNIGEN_RUNNER(zeidis2019_chaplygin, ),
                 OMNIGEN_DYNAMICS(zeidis2019_chaplygin), 19);
}

TEST_CASE("pseudo-inverse header: inverse_dynamics gives the torques whose rhs is the requested qddot") {
  namespace pm = omnigen::models::zeidis2019_pinv;
  std::vector<double> c(pm::nc + 1);
  pm::prepare(pm::default_params.data(), c.data());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x(pm::nx), a(pm::nx - 3), u(pm::nu), f(pm::nx);
    for (auto& v : x) v = U(rng);
    for (auto& v : a) v = U(rng);
    pm::inverse_dynamics(x.data(), a.data(), c.data(), u.data());
    pm::rhs(x.data(), u.data(), c.data(), f.data());
    for (size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(f[3 + k] - a[k]));
  }
  CHECK(worst < 1e-12);
}

// ---- contact forces and normal loads of the Chaplygin header (issue 17, docs/contact.md) ----
namespace {

struct Contact {
  std::function<void(const double*, const double*, const double*, double*)> forces, loads;
};
#define OMNIGEN_CONTACT(NS)                                                                                          \
  Contact {                                                                                                          \
    [](const double* x, const double* u, const double* c, double* F) { omnigen::models::NS::contact_forces(x, u, c, F); }, \
        [](const double* x, const double* u, const double* c, double* N) { omnigen::models::NS::normal_loads(x, u, c, N); } \
  }

// At random states and torques: the Chaplygin header's ground forces and normal loads equal the quasi-velocity
// header's (which tests/emit/test_contact.cpp checks against the first-principles multipliers and Newton-Euler).
void check_contact(const Runner& q, const Contact& cq, const Runner& ch, const Contact& cc, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  double worst_f = 0, worst_n = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> xq = {U(rng), U(rng), 3 * U(rng), U(rng), U(rng), 2 * U(rng)}, u(static_cast<size_t>(q.nu));
    for (auto& t : u) t = 0.2 * U(rng);
    const std::vector<double> xc = to_chaplygin(q, ch, xq);
    std::vector<double> Fq(2 * static_cast<size_t>(q.nw)), Fc(Fq.size()), Nq(static_cast<size_t>(q.nw)), Nc(Nq.size());
    cq.forces(xq.data(), u.data(), q.c.data(), Fq.data());
    cc.forces(xc.data(), u.data(), ch.c.data(), Fc.data());
    cq.loads(xq.data(), u.data(), q.c.data(), Nq.data());
    cc.loads(xc.data(), u.data(), ch.c.data(), Nc.data());
    double fs = 1, ns = 1;
    for (double v : Fq) fs = std::max(fs, std::abs(v));
    for (double v : Nq) ns = std::max(ns, std::abs(v));
    for (size_t i = 0; i < Fq.size(); ++i) worst_f = std::max(worst_f, std::abs(Fq[i] - Fc[i]) / fs);
    for (size_t i = 0; i < Nq.size(); ++i) worst_n = std::max(worst_n, std::abs(Nq[i] - Nc[i]) / ns);
  }
  MESSAGE("n = " << q.nw << ": Chaplygin vs quasi contact forces " << worst_f << ", normal loads " << worst_n);
  // The 1e-9; the two are the same formulas of the same motion, so the measured gap is rounding (~1e-15).
  CHECK(worst_f < 1e-9);
  CHECK(worst_n < 1e-9);
}

}  // namespace

TEST_CASE("Chaplygin header: contact forces and normal loads equal the quasi-velocity header's, n = 3..8") {
  check_contact(OMNIGEN_RUNNER(contact3, ), OMNIGEN_CONTACT(contact3), OMNIGEN_RUNNER(contact3_chaplygin, ), OMNIGEN_CONTACT(contact3_chaplygin), 17);
  check_contact(OMNIGEN_RUNNER(contact4, ), OMNIGEN_CONTACT(contact4), OMNIGEN_RUNNER(contact4_chaplygin, ), OMNIGEN_CONTACT(contact4_chaplygin), 18);
  check_contact(OMNIGEN_RUNNER(random3, ), OMNIGEN_CONTACT(random3), OMNIGEN_RUNNER(random3_chaplygin, ), OMNIGEN_CONTACT(random3_chaplygin), 33);
  check_contact(OMNIGEN_RUNNER(random5, ), OMNIGEN_CONTACT(random5), OMNIGEN_RUNNER(random5_chaplygin, ), OMNIGEN_CONTACT(random5_chaplygin), 53);
  check_contact(OMNIGEN_RUNNER(random8, ), OMNIGEN_CONTACT(random8), OMNIGEN_RUNNER(random8_chaplygin, ), OMNIGEN_CONTACT(random8_chaplygin), 83);
  check_contact(OMNIGEN_RUNNER(zeidis2019, ), OMNIGEN_CONTACT(zeidis2019), OMNIGEN_RUNNER(zeidis2019_chaplygin, ),
                OMNIGEN_CONTACT(zeidis2019_chaplygin), 20);
}
