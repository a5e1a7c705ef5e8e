// Contact forces, normal loads and utilisation of the vehicle on a sphere (docs/contact.md, "On a sphere"), against
// the Newton-Euler model of tests/support/sphere_newton_euler.hpp, which solves the contact multipliers Lambda_i
// (the force along each roller axis) as unknowns beside omegadot and the spin accelerations:
//  - contact_forces = Lambda_i alpha_i, body axes, at random states, verticals and torques;
//  - the normal loads satisfy the whole vehicle's linear momentum balance, sum_i N_i e_i = m a_G + m g gamma -
//    sum_i Lambda_i alpha_i, with m, m r0 and a_G computed here body by body from the Newton-Euler vehicle and
//    its omegadot, and they are its minimum-norm solution (Eigen's complete orthogonal decomposition, not the
//    header's E^T (E E^T)^-1); for three wheels that is the only solution;
//  - at rest (omega = 0, gravity on): the holding torques of inverse_dynamics give sum_i (N_i e_i + F_i) = m g
//    gamma, and Fig. 8b's layout with its centre of mass straight below the centre has the closed-form loads;
//  - utilisation through the runtime (omnigen/contact.hpp, three force components per wheel) = |Lambda_i| / (mu_i N_i).
// Layouts: tests/data/sphere_contact.yaml (Fig. 8b with mass, gravity and mu), sphere_random3.yaml (inside, 3
// wheels) and sphere_random4.yaml (outside, 4 wheels: loads of equal radial stiffnesses), tilted rollers and
// massive wheels in the random ones.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "omnigen/any_model.hpp"
#include "omnigen/contact.hpp"
#include "sphere_contact.hpp"
#include "sphere_random3.hpp"
#include "sphere_random4.hpp"
#include "support/parameters_by_name.hpp"
#include "support/sphere_newton_euler.hpp"

namespace {

// sphere_random{3,4}.yaml by the spec's own definitions (wheels: ne::spec_wheels); the platform about its own
// centre of mass.
ne::Vehicle random_layout(const Param& p, int nw, bool inside) {
  ne::Vehicle v;
  v.R = p("R"), v.g = p("g"), v.inside = inside;
  v.wheels = ne::spec_wheels(p, nw, inside);
  v.m0 = p("m");
  v.c0 = ne::V3(p("cx"), p("cy"), p("cz"));
  v.Ic << p("I11"), p("I12"), p("I13"), p("I12"), p("I22"), p("I23"), p("I13"), p("I23"), p("I33");
  return v;
}

// sphere_contact.yaml: Fig. 8b's wheels (massless but for the axial inertia J) and the vehicle's totals about the
// centre, centre of mass (0, 0, r0).
ne::Vehicle fig8b_layout(const Param& p) {
  ne::Vehicle v;
  v.R = p("R"), v.g = p("g"), v.inside = true;
  const double a = p("a"), b = p("b"), h = p("h"), J = p("J"), z1 = std::sqrt(std::pow(v.R - h, 2) - a * a),
               z3 = std::sqrt(std::pow(v.R - h, 2) - b * b);
  v.wheels = {{{a, 0, z1}, ne::V3(-z1, 0, a).normalized(), {0, 1, 0}, h, 0, J, 0},
              {{-a, 0, z1}, ne::V3(-z1, 0, -a).normalized(), {0, 1, 0}, h, 0, J, 0},
              {{0, b, z3}, ne::V3(0, z3, -b).normalized(), {1, 0, 0}, h, 0, J, 0}};
  ne::M3 I;
  I << p("I11"), 0, 0, 0, p("I22"), p("I23"), 0, p("I23"), p("I33");
  for (const auto& w : v.wheels) I -= ne::wheel_inertia(w);
  v.m0 = p("m"), v.c0 = ne::V3(0, 0, p("r0"));
  v.Ic = I - ne::point_inertia(v.m0, v.c0);
  return v;
}

// The direction of the normal force on wheel i: toward the centre inside, away from it outside.
ne::V3 normal_of(const ne::Vehicle& v, size_t i) { return (v.inside ? -1.0 : 1.0) * v.wheels[i].r.normalized(); }

struct Mass {
  double total = 0;
  ne::V3 moment = ne::V3::Zero();  // first moment about the centre
};
Mass mass_of(const ne::Vehicle& v) {
  Mass m{v.m0, v.m0 * v.c0};
  for (const auto& w : v.wheels) m.total += w.m, m.moment += w.m * w.r;
  return m;
}

struct Worst {
  double force = 0, balance = 0, min_norm = 0, util = 0, rest = 0;
  int util_checked = 0;  // loaded wheels with mu whose utilisation was compared
};

// At 20 random states, verticals and torques: forces, balance, minimum norm, utilisation; at 5 random verticals
// at rest with the holding torques: the static balance.
Worst check_model(const omnigen::ModelTable& table, const ne::Vehicle& v, unsigned seed) {
  const omnigen::AnyModel m = omnigen::any_model(table);
  REQUIRE(m.surface == "sphere");
  REQUIRE(omnigen::force_components(m) == 3);
  REQUIRE(omnigen::has_contact(m));
  const size_t n = v.wheels.size();
  REQUIRE(m.nw == static_cast<int>(n));
  std::vector<double> c(static_cast<size_t>(m.nc) + 1), mu(n);
  m.prepare(m.default_params.data(), c.data());
  m.friction_coefficients(c.data(), mu.data());
  const Mass mass = mass_of(v);
  Eigen::MatrixXd E(3, static_cast<Eigen::Index>(n));
  for (size_t i = 0; i < n; ++i) E.col(static_cast<Eigen::Index>(i)) = normal_of(v, i);
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(E);
  std::mt19937_64 rng(seed);
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  Worst w;
  for (int k = 0; k < 20; ++k) {
    const ne::V3 omega(U(-3, 3), U(-3, 3), U(-3, 3)), gamma = ne::V3(U(-1, 1), U(-1, 1), U(-1, 1)).normalized();
    std::vector<double> tau(n);
    for (auto& t : tau) t = U(-0.3, 0.3);
    const ne::Result ref = ne::solve(v, omega, gamma, tau);
    const double x[6] = {omega(0), omega(1), omega(2), gamma(0), gamma(1), gamma(2)};
    std::vector<double> F(3 * n), N(n);
    m.contact_forces(x, tau.data(), c.data(), F.data());
    m.normal_loads(x, tau.data(), c.data(), N.data());
    // The balance's right-hand side from Newton-Euler: m a_G + m g gamma - sum_i Lambda_i alpha_i.
    ne::V3 rhs = ref.omegadot.cross(mass.moment) + omega.cross(omega.cross(mass.moment)) + mass.total * v.g * gamma, lhs = ne::V3::Zero();
    double scale = mass.total * v.g + (ref.omegadot.norm() + omega.squaredNorm()) * mass.moment.norm();
    for (size_t i = 0; i < n; ++i) {
      const ne::V3 want = ref.Lambda[i] * v.wheels[i].alpha, got(F[3 * i], F[3 * i + 1], F[3 * i + 2]);
      w.force = std::max(w.force, (got - want).norm() / std::max(1.0, want.norm()));
      rhs -= want;
      scale += want.norm();
      lhs += N[i] * normal_of(v, i);
    }
    w.balance = std::max(w.balance, (lhs - rhs).norm() / scale);
    const Eigen::VectorXd Nref = cod.solve(Eigen::VectorXd(rhs));  // minimum-norm least squares
    for (size_t i = 0; i < n; ++i) w.min_norm = std::max(w.min_norm, std::abs(N[i] - Nref(static_cast<Eigen::Index>(i))) / scale);
    // The runtime's utilisation (three components per wheel) against |Lambda_i| / (mu_i N_i) from the references.
    const omnigen::ContactSample s = omnigen::contact_at(m, c, x, tau.data());
    for (size_t i = 0; i < n; ++i) {
      if (!m.mu_given[i]) {
        CHECK(std::isnan(s.util[i]));
        continue;
      }
      const double Ni = Nref(static_cast<Eigen::Index>(i));
      if (!(Ni > 1e-6 * scale)) continue;  // lift-off: checked by the sign rule in contact.hpp, not a ratio
      const double want = std::abs(ref.Lambda[i]) / (mu[i] * Ni);
      w.util = std::max(w.util, std::abs(s.util[i] - want) / std::max(1.0, want));
      ++w.util_checked;
    }
  }
  // At rest: the torques that hold the vehicle (omegadot = 0); the contact forces then carry the weight alone.
  for (int k = 0; k < 5; ++k) {
    const ne::V3 gamma = ne::V3(U(-1, 1), U(-1, 1), U(-1, 1)).normalized();
    const double x[6] = {0, 0, 0, gamma(0), gamma(1), gamma(2)}, zero[3] = {0, 0, 0};
    std::vector<double> u(n), F(3 * n), N(n);
    m.inverse_dynamics(x, zero, c.data(), u.data());
    m.contact_forces(x, u.data(), c.data(), F.data());
    m.normal_loads(x, u.data(), c.data(), N.data());
    ne::V3 total = ne::V3::Zero();
    for (size_t i = 0; i < n; ++i) total += N[i] * normal_of(v, i) + ne::V3(F[3 * i], F[3 * i + 1], F[3 * i + 2]);
    w.rest = std::max(w.rest, (total - mass.total * v.g * gamma).norm() / (mass.total * v.g));
  }
  return w;
}

void report_and_check(const char* name, const Worst& w) {
  MESSAGE(std::string(name) << ": forces vs Newton-Euler " << w.force << ", balance " << w.balance << ", minimum norm " << w.min_norm
                << ", utilisation " << w.util << " (" << w.util_checked
                             << " loaded wheels with mu), at rest " << w.rest);
  // Two formulations of the same equations in double precision (the header's prepared inverses and CSE against a
  // full-pivot LU of the 3 + 2n Newton-Euler system): rounding, ~1e-15 relative; 1e-9 leaves room for the
  // conditioning of the random layouts and would still catch any wrong term (a missing m a_G or a sign is O(1)).
  CHECK(w.force < 1e-9);
  CHECK(w.balance < 1e-9);
  CHECK(w.min_norm < 1e-9);
  CHECK(w.util < 1e-9);
  CHECK(w.rest < 1e-9);
}

}  // namespace

TEST_CASE("sphere contact forces and normal loads equal Newton-Euler's multipliers and the linear momentum balance") {
  namespace mc = omnigen::models::sphere_contact;
  namespace m3 = omnigen::models::sphere_random3;
  namespace m4 = omnigen::models::sphere_random4;
  const std::vector<double> pc(mc::default_params.begin(), mc::default_params.end());
  const std::vector<double> p3(m3::default_params.begin(), m3::default_params.end());
  const std::vector<double> p4(m4::default_params.begin(), m4::default_params.end());
  const ne::Vehicle vc = fig8b_layout(params_of(mc::param_names, pc));
  REQUIRE(vc.g > 0);
  REQUIRE(mc::mu_given[0]);
  const Worst wc = check_model(mc::table, vc, 17);
  report_and_check("sphere_contact (Fig. 8b with mu, inside)", wc);
  CHECK(wc.util_checked >= 15);  // of 60 wheel samples, some lifted off (random verticals); enough were loaded
  report_and_check("sphere_random3 (inside)", check_model(m3::table, random_layout(params_of(m3::param_names, p3), 3, true), 3));
  report_and_check("sphere_random4 (outside, 4 wheels)", check_model(m4::table, random_layout(params_of(m4::param_names, p4), 4, false), 4));
}

TEST_CASE("sphere at rest with its centre of mass below the centre: the closed-form loads of Fig. 8b's layout") {
  namespace mc = omnigen::models::sphere_contact;
  const omnigen::AnyModel m = omnigen::any_model(mc::table);
  std::vector<double> p(mc::default_params.begin(), mc::default_params.end()), c(static_cast<size_t>(mc::nc) + 1);
  mc::prepare(p.data(), c.data());
  const Param par = params_of(mc::param_names, p);
  // gamma = -e3: the centre of mass (0, 0, r0 > 0) hangs straight below the centre; no torque, no motion, Lambda = 0.
  // sum N_i r_i / |r_i| = m g e3 with r_1,2 = (+-a, 0, z1), r_3 = (0, b, z3): N_3 = 0 (y), N_1 = N_2 (x) and
  // N_1 = N_2 = m g |r| / (2 z1), |r| = R - h.
  const double x[6] = {0, 0, 0, 0, 0, -1}, u[3] = {0, 0, 0};
  const double R = par("R"), h = par("h"), a = par("a"), z1 = std::sqrt(std::pow(R - h, 2) - a * a), mg = par("m") * par("g");
  const omnigen::ContactSample s = omnigen::contact_at(m, c, x, u);
  MESSAGE("at rest: N = " << s.N[0] << ", " << s.N[1] << ", " << s.N[2] << " N (m g = " << mg << " N)");
  CHECK(s.N[0] == doctest::Approx(mg * (R - h) / (2 * z1)).epsilon(1e-13));
  CHECK(s.N[1] == doctest::Approx(mg * (R - h) / (2 * z1)).epsilon(1e-13));
  CHECK(std::abs(s.N[2]) < 1e-13 * mg);
  for (double f : s.F) CHECK(std::abs(f) < 1e-13 * mg);
}
