// Body friction (platform.friction) in the generated headers, against references written here:
//  - the quasi-velocity model against the first-principles full-coordinate model (tests/support/fullcoord.hpp) with
//    the friction force and moment added as external generalised forces, computed here from the law as the issue
//    states it (force at the whole vehicle's centre of mass, computed here from the masses), in the world frame;
//  - Chaplygin's equations against the quasi-velocity model (same motion: qddot = B_I zdot, same reactions), and the
//    pseudo-inverse model's friction increment against M* dqddot = P^T Q (M* and P read from its energy and
//    body_velocity routines, Q from the law);
//  - jac_x, jac_u, jac_p against central finite differences; inverse_dynamics inverts rhs;
//  - the regressor: Y theta - bu = 0 at zdot = rhs, Y theta = Y_base beta; the symmetric layout's base parameters.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "body_friction3.hpp"
#include "body_friction3_chaplygin.hpp"
#include "body_friction3_pinv.hpp"
#include "body_friction_kiwi.hpp"
#include "support/central_differences.hpp"
#include "support/fullcoord.hpp"

namespace {

namespace q3 = omnigen::models::body_friction3;
namespace ch3 = omnigen::models::body_friction3_chaplygin;
namespace pi3 = omnigen::models::body_friction3_pinv;
namespace kw = omnigen::models::body_friction_kiwi;

// The test vehicle of tests/data/body_friction3.yaml at parameters p (order m0, J0, m1, m3, Fb, cb, Mb, czb, v0).
struct Vehicle3 {
  FcVehicle fc;
  double F, c, Mz, cz, v0, w0;
};

Vehicle3 vehicle3(const std::vector<double>& p) {
  const double deg = M_PI / 180;
  auto wheel = [&](double x, double y, double beta, double gamma, double r, double m, double Ia, double Id) {
    const double tx = std::cos(beta), ty = std::sin(beta);
    return FcWheel{x, y, tx, ty, std::cos(gamma) * tx - std::sin(gamma) * ty, std::cos(gamma) * ty + std::sin(gamma) * tx,
                   r, m, Ia, Id};
  };
  Vehicle3 v;
  v.fc = {p[0], p[1], 0.05, 0.02,
          {wheel(0, 0.16, 180 * deg, 0, 0.05, p[2], 0.0005, 0.00026), wheel(-0.14, -0.08, -60 * deg, 45 * deg, 0.05, p[2], 0.0005, 0.00026),
           wheel(0.13, -0.075, 60 * deg, 0, 0.04, p[3], 0.00024, 0.000125)}};
  v.F = p[4], v.c = p[5], v.Mz = p[6], v.cz = p[7], v.v0 = p[8], v.w0 = 0.05;
  return v;
}

// The friction as generalised forces on (x, y, phi), world frame: F_w = -F v/sqrt(|v|^2 + v0^2) - c v at the centre
// of mass c of platform and wheels (v its world velocity), moment (R S c) . F_w - Mz w/sqrt(w^2 + w0^2) - cz w.
std::vector<double> friction_world(const Vehicle3& v, const FcState& s) {
  double m = v.fc.m0, mx = v.fc.m0 * v.fc.cx, my = v.fc.m0 * v.fc.cy;
  for (const auto& w : v.fc.wheels) m += w.mass, mx += w.mass * w.x, my += w.mass * w.y;
  const double cx = mx / m, cy = my / m, C = std::cos(s.phi), S = std::sin(s.phi);
  const double rx = C * cx - S * cy, ry = S * cx + C * cy;  // R c
  const double Xd = C * s.v1 - S * s.v2, Yd = S * s.v1 + C * s.v2;
  const double vx = Xd - s.omega * ry, vy = Yd + s.omega * rx;  // (x, y)' + omega e_z x R c
  const double k = v.F / std::sqrt(vx * vx + vy * vy + v.v0 * v.v0) + v.c;
  const double fx = -k * vx, fy = -k * vy;
  const double M = -v.Mz * s.omega / std::sqrt(s.omega * s.omega + v.w0 * v.w0) - v.cz * s.omega;
  return {fx, fy, -ry * fx + rx * fy + M};
}

std::vector<double> perturbed(const double* defaults, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> p(defaults, defaults + n);
  for (auto& x : p) x *= 1 + 0.3 * U(rng);
  return p;
}

// jac_x, jac_u, jac_p of model M against central differences of prepare + rhs. Step 1e-6: truncation ~1e-12 and
// rounding ~1e-10 relative to the entries, compared at 1e-6 of the largest entry of the Jacobian.
template <class M>
void check_jacobians(const std::vector<double>& p, const std::vector<double>& x, const std::vector<double>& u) {
  std::vector<double> c(M::nc);
  M::prepare(p.data(), c.data());
  std::vector<double> Jx(M::nx * M::nx), Ju(M::nx * M::nu), Jp(M::nx * M::np);
  M::jac_x(x.data(), u.data(), c.data(), Jx.data());
  M::jac_u(x.data(), u.data(), c.data(), Ju.data());
  M::jac_p(x.data(), u.data(), p.data(), c.data(), Jp.data());
  auto compare = [](const std::vector<double>& J, const std::vector<double>& D, const char* what) {
    double scale = 0;
    for (double d : D) scale = std::max(scale, std::abs(d));
    for (size_t k = 0; k < J.size(); ++k) {
      INFO(what, " entry ", k, ": ", J[k], " vs finite differences ", D[k]);
      CHECK(std::abs(J[k] - D[k]) <= 1e-6 * scale);
    }
  };
  compare(Jx, central([&](const std::vector<double>& xx, std::vector<double>& f) { M::rhs(xx.data(), u.data(), c.data(), f.data()); }, x, M::nx, 1e-6), "jac_x");
  compare(Ju, central([&](const std::vector<double>& uu, std::vector<double>& f) { M::rhs(x.data(), uu.data(), c.data(), f.data()); }, u, M::nx, 1e-6), "jac_u");
  compare(Jp, central([&](const std::vector<double>& pp, std::vector<double>& f) {
            std::vector<double> cc(M::nc);
            M::prepare(pp.data(), cc.data());
            M::rhs(x.data(), u.data(), cc.data(), f.data());
          }, p, M::nx, 1e-6), "jac_p");
}

}  // namespace

TEST_CASE("body friction: the quasi-velocity model against first principles with the friction forces added") {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 30; ++trial) {
    const std::vector<double> p = perturbed(q3::default_params.data(), q3::np, rng);
    const Vehicle3 v = vehicle3(p);
    // Speeds from 0.01 to 1 m/s (around the smoothing speed and well above it).
    const double speed = std::pow(10.0, -2 + 2 * (trial % 10) / 9.0);
    const std::array<double, 6> x = {U(rng), U(rng), 3 * U(rng), speed * U(rng), speed * U(rng), 3 * speed * U(rng)};
    const std::array<double, 3> u = {0.3 * U(rng), 0.3 * U(rng), 0.3 * U(rng)};
    std::array<double, q3::nc> c{};
    std::array<double, 6> f{};
    std::array<double, 3> lambda{};
    q3::prepare(p.data(), c.data());
    q3::rhs(x.data(), u.data(), c.data(), f.data());
    q3::reactions(x.data(), u.data(), c.data(), lambda.data());
    const FcState s{x[0], x[1], x[2], x[3], x[4], x[5]};
    const FcResult r = fullcoord_solve(v.fc, s, {u[0], u[1], u[2]}, friction_world(v, s));
    const FcResult r0 = fullcoord_solve(v.fc, s, {u[0], u[1], u[2]});
    // Accelerations are O(1-100); the saddle-point solve and S^-1 agree to ~1e-13 relative.
    INFO("trial ", trial, " speed ", speed);
    CHECK(f[3] == doctest::Approx(r.v1dot).epsilon(1e-9).scale(1));
    CHECK(f[4] == doctest::Approx(r.v2dot).epsilon(1e-9).scale(1));
    CHECK(f[5] == doctest::Approx(r.omegadot).epsilon(1e-9).scale(1));
    for (int i = 0; i < 3; ++i) CHECK(lambda[static_cast<size_t>(i)] == doctest::Approx(r.lambda[static_cast<size_t>(i)]).epsilon(1e-9).scale(1e-3));
    // The friction matters at these numbers (the test would fail without it).
    CHECK(std::abs(r.v1dot - r0.v1dot) + std::abs(r.v2dot - r0.v2dot) + std::abs(r.omegadot - r0.omegadot) > 1e-3);
    // inverse_dynamics gives the torques back.
    std::array<double, 3> tau{};
    q3::inverse_dynamics(x.data(), f.data() + 3, c.data(), tau.data());
    for (int i = 0; i < 3; ++i) CHECK(tau[static_cast<size_t>(i)] == doctest::Approx(u[static_cast<size_t>(i)]).epsilon(1e-9).scale(1e-3));
    if (trial < 5) check_jacobians<q3::model>(p, {x.begin(), x.end()}, {u.begin(), u.end()});
  }
}

TEST_CASE("body friction: Chaplygin's equations move as the quasi-velocity model; the pseudo-inverse model's increment is M*^-1 P^T Q") {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(-1, 1);
  // Which wheel rate each Chaplygin state is (rate_<wheel>).
  std::array<int, 3> wheel_of{};
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i)
      if (std::string(ch3::state_names[static_cast<size_t>(3 + k)]) == std::string("rate_") + q3::wheel_names[static_cast<size_t>(i)]) wheel_of[static_cast<size_t>(k)] = i;
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> p = perturbed(q3::default_params.data(), q3::np, rng);
    const double speed = std::pow(10.0, -2 + 2 * (trial % 10) / 9.0);
    const std::array<double, 6> x = {U(rng), U(rng), 3 * U(rng), speed * U(rng), speed * U(rng), 3 * speed * U(rng)};
    const std::array<double, 3> u = {0.3 * U(rng), 0.3 * U(rng), 0.3 * U(rng)};
    std::array<double, q3::nc> cq{};
    std::array<double, ch3::nc> cc{};
    q3::prepare(p.data(), cq.data());
    ch3::prepare(p.data(), cc.data());
    std::array<double, 6> fq{}, fc{}, xc = x;
    std::array<double, 3> rates{}, rates_dot{}, lq{}, lc{};
    q3::rhs(x.data(), u.data(), cq.data(), fq.data());
    q3::wheel_rates(x.data(), cq.data(), rates.data());
    // Wheel rates are linear in z with constant coefficients: their derivatives are the rates at z = zdot.
    const std::array<double, 6> xd = {0, 0, 0, fq[3], fq[4], fq[5]};
    q3::wheel_rates(xd.data(), cq.data(), rates_dot.data());
    for (int k = 0; k < 3; ++k) xc[static_cast<size_t>(3 + k)] = rates[static_cast<size_t>(wheel_of[static_cast<size_t>(k)])];
    ch3::rhs(xc.data(), u.data(), cc.data(), fc.data());
    INFO("trial ", trial);
    for (int k = 0; k < 3; ++k) CHECK(fc[static_cast<size_t>(3 + k)] == doctest::Approx(rates_dot[static_cast<size_t>(wheel_of[static_cast<size_t>(k)])]).epsilon(1e-9).scale(1));
    for (int k = 0; k < 3; ++k) CHECK(fc[static_cast<size_t>(k)] == doctest::Approx(fq[static_cast<size_t>(k)]).epsilon(1e-12).scale(1));
    q3::reactions(x.data(), u.data(), cq.data(), lq.data());
    ch3::reactions(xc.data(), u.data(), cc.data(), lc.data());
    for (int i = 0; i < 3; ++i) CHECK(lc[static_cast<size_t>(i)] == doctest::Approx(lq[static_cast<size_t>(i)]).epsilon(1e-9).scale(1e-3));
    std::array<double, 3> tau{};
    ch3::inverse_dynamics(xc.data(), fc.data() + 3, cc.data(), tau.data());
    for (int i = 0; i < 3; ++i) CHECK(tau[static_cast<size_t>(i)] == doctest::Approx(u[static_cast<size_t>(i)]).epsilon(1e-9).scale(1e-3));
    if (trial < 3) check_jacobians<ch3::model>(p, {xc.begin(), xc.end()}, {u.begin(), u.end()});

    // Pseudo-inverse model at the same wheel rates (its state: all three), with and without the friction
    // coefficients (Fb, cb, Mb, czb set to 0): M* (qdd - qdd0) = P^T Q(z), z = P qdot.
    std::array<double, pi3::nc> cp{}, cp0{};
    std::vector<double> p0 = p;
    for (int k = 4; k < 8; ++k) p0[static_cast<size_t>(k)] = 0;
    pi3::prepare(p.data(), cp.data());
    pi3::prepare(p0.data(), cp0.data());
    std::array<double, 6> xp = x, fp{}, fp0{};
    for (int i = 0; i < 3; ++i) xp[static_cast<size_t>(3 + i)] = rates[static_cast<size_t>(i)];  // state order = wheel order
    pi3::rhs(xp.data(), u.data(), cp.data(), fp.data());
    pi3::rhs(xp.data(), u.data(), cp0.data(), fp0.data());
    // M* by polarisation of the energy, P from body_velocity at unit rates.
    double Ms[3][3], P[3][3];
    auto energy_at = [&](const std::array<double, 3>& qd) {
      std::array<double, 6> xx = {0, 0, 0, qd[0], qd[1], qd[2]};
      double E = 0;
      pi3::energy(xx.data(), cp.data(), &E);
      return E;
    };
    for (int a = 0; a < 3; ++a) {
      std::array<double, 3> ea{}, z{};
      ea[static_cast<size_t>(a)] = 1;
      std::array<double, 6> xx = {0, 0, 0, ea[0], ea[1], ea[2]};
      pi3::body_velocity(xx.data(), cp.data(), z.data());
      for (int b = 0; b < 3; ++b) P[b][a] = z[static_cast<size_t>(b)];
      for (int b = 0; b < 3; ++b) {
        std::array<double, 3> eab = ea;
        eab[static_cast<size_t>(b)] += 1;
        std::array<double, 3> eb{};
        eb[static_cast<size_t>(b)] = 1;
        Ms[a][b] = energy_at(eab) - energy_at(ea) - energy_at(eb);  // (e_a + e_b)^T M (e_a + e_b)/2 - ... = M_ab
      }
    }
    std::array<double, 3> zp{};
    pi3::body_velocity(xp.data(), cp.data(), zp.data());
    // Q(z) in the body frame: the world-frame law at phi = 0.
    const std::vector<double> Q = friction_world(vehicle3(p), {0, 0, 0, zp[0], zp[1], zp[2]});
    for (int a = 0; a < 3; ++a) {
      double lhs = 0, rhs = 0;
      for (int b = 0; b < 3; ++b) lhs += Ms[a][b] * (fp[static_cast<size_t>(3 + b)] - fp0[static_cast<size_t>(3 + b)]);
      for (int b = 0; b < 3; ++b) rhs += P[b][a] * Q[static_cast<size_t>(b)];
      CHECK(lhs == doctest::Approx(rhs).epsilon(1e-9).scale(1e-3));
    }
    if (trial < 2) check_jacobians<pi3::model>(p, {xp.begin(), xp.end()}, {u.begin(), u.end()});
  }
}

namespace {

template <class NS_model, int nt, int nb, class Reg, class Base>
void check_regressor(const double* defaults, int np, int nc, Reg regressor, Base base, const int* theta_index,
                     const int* base_columns, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> p = perturbed(defaults, np, rng);
    std::vector<double> c(static_cast<size_t>(nc)), Y(3 * nt), bu(3), beta(nb);
    NS_model::prepare(p.data(), c.data());
    const double speed = std::pow(10.0, -2 + 2 * (trial % 10) / 9.0);
    std::vector<double> x = {U(rng), U(rng), 3 * U(rng), speed * U(rng), speed * U(rng), 3 * speed * U(rng)}, u(3), f(6);
    for (auto& v : u) v = 0.3 * U(rng);
    NS_model::rhs(x.data(), u.data(), c.data(), f.data());
    regressor(x.data(), f.data() + 3, u.data(), p.data(), Y.data(), bu.data());
    base(p.data(), beta.data());
    for (int a = 0; a < 3; ++a) {
      double yt = 0, yb = 0, scale = std::abs(bu[static_cast<size_t>(a)]);
      for (int j = 0; j < nt; ++j) {
        yt += Y[static_cast<size_t>(a * nt + j)] * p[static_cast<size_t>(theta_index[j])];
        scale += std::abs(Y[static_cast<size_t>(a * nt + j)] * p[static_cast<size_t>(theta_index[j])]);
      }
      for (int k = 0; k < nb; ++k) yb += Y[static_cast<size_t>(a * nt + base_columns[k])] * beta[static_cast<size_t>(k)];
      // A sum of terms of size `scale`, rounded in S^-1 and the sums: 1e-12 relative.
      CHECK(std::abs(yt - bu[static_cast<size_t>(a)]) <= 1e-12 * scale);
      CHECK(std::abs(yt - yb) <= 1e-12 * scale);
    }
  }
}

}  // namespace

TEST_CASE("body friction: the regressor reproduces the dynamics and is linear in the friction coefficients") {
  check_regressor<q3::model, q3::ntheta, q3::nbase>(q3::default_params.data(), q3::np, q3::nc, q3::regressor<double>,
                                                    q3::base_parameters<double>, q3::theta_index.data(), q3::base_columns.data(), 1);
  check_regressor<kw::model, kw::ntheta, kw::nbase>(kw::default_params.data(), kw::np, kw::nc, kw::regressor<double>,
                                                    kw::base_parameters<double>, kw::theta_index.data(), kw::base_columns.data(), 2);
  // body_friction3: its centre of mass depends on the masses, so only J0 and the four friction coefficients are
  // theta (the masses are read from p like the geometry).
  const std::vector<std::string> theta3(q3::theta_names.begin(), q3::theta_names.end());
  CHECK(theta3 == std::vector<std::string>{"J0", "Fb", "cb", "Mb", "czb"});
  // The symmetric kiwi: the centre of mass is at O for every mass; equal axle viscosities b are the isotropic body
  // drag (3 b / (2 r^2)) |v| and yaw drag 3 L^2 b / r^2 omega, so cz is a combination of b1 + b2 + b3 and cv:
  // cz e3 e3^T = r^2/(3 L^2) sum_i g_i g_i^T / r^2 - 1/(2 L^2) diag(1, 1, 0). One base parameter fewer than theta.
  CHECK(kw::ntheta == 11);
  // mw is dependent as in kiwi3 (m0 + 3 mw, J0 + 3 L^2 mw), and so is cz.
  CHECK(kw::nbase == kw::ntheta - 2);
  // Linear in the friction coefficients: Y does not depend on them (Y at coefficients doubled is the same).
  std::vector<double> p(kw::default_params.begin(), kw::default_params.end()), p2 = p;
  for (const char* name : {"F", "cv", "Mz", "cz"})
    for (int k = 0; k < kw::np; ++k)
      if (std::string(kw::param_names[static_cast<size_t>(k)]) == name) p2[static_cast<size_t>(k)] *= 2;
  const std::array<double, 6> x = {0.1, -0.2, 0.3, 0.2, -0.1, 0.5};
  const std::array<double, 3> a = {0.3, 0.1, -0.2}, u = {0.1, 0.2, 0.3};
  std::array<double, 3 * kw::ntheta> Y1{}, Y2{};
  std::array<double, 3> b1{}, b2{};
  kw::regressor(x.data(), a.data(), u.data(), p.data(), Y1.data(), b1.data());
  kw::regressor(x.data(), a.data(), u.data(), p2.data(), Y2.data(), b2.data());
  for (size_t k = 0; k < Y1.size(); ++k) CHECK(Y1[k] == Y2[k]);
  // The Coulomb column of the body is -v_c / sqrt(|v_c|^2 + eps^2) (default eps 0.01 m/s), centre of mass at O.
  int jF = -1;
  for (int j = 0; j < kw::ntheta; ++j)
    if (std::string(kw::theta_names[static_cast<size_t>(j)]) == "F") jF = j;
  REQUIRE(jF >= 0);
  const double n = std::sqrt(x[3] * x[3] + x[4] * x[4] + 1e-4);
  CHECK(Y1[static_cast<size_t>(jF)] == doctest::Approx(x[3] / n).epsilon(1e-14));  // residual = ... - Q: +v/n
  CHECK(Y1[static_cast<size_t>(kw::ntheta + jF)] == doctest::Approx(x[4] / n).epsilon(1e-14));
  CHECK(Y1[static_cast<size_t>(2 * kw::ntheta + jF)] == doctest::Approx(0).scale(1e-14));
}
