// Contact forces and normal loads of the generated quasi-velocity headers (issue 17, docs/contact.md) against
// references computed here, independently of the generator:
//  - the multipliers of the first-principles full-coordinate model (tests/support/fullcoord.hpp): the no-slip row
//    of wheel i pushes the vehicle with -Lambda_i a_i at its contact, which must be contact_forces (1e-9);
//  - Newton-Euler for the whole vehicle in the world frame, with the accelerations of the first-principles model:
//    sum of ground forces = sum m_k a_k, sum N_i = m g, and the moments about the vehicle's centre of mass (at its
//    height) of ground forces and normal loads = the rate of angular momentum of every body;
//  - at rest: the lever rule (barycentric coordinates of the CoM for three wheels, the closed form of a rectangle
//    on equal stiffnesses for four).
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "borisov2015_mecanum.hpp"
#include "contact3.hpp"
#include "contact4.hpp"
#include "hex6.hpp"
#include "kiwi3.hpp"
#include "spec/spec.hpp"
#include "support/fullcoord.hpp"
#include "symbolic/symbols.hpp"
#include "zeidis2019.hpp"

namespace {

using omnigen::evaluate;
using omnigen::sym;

#define CONTACT_MODEL(NS, SPEC_PATH)                                                                              \
  struct NS##_contact {                                                                                           \
    static constexpr int nx = omnigen::models::NS::nx, nu = omnigen::models::NS::nu, np = omnigen::models::NS::np; \
    static constexpr int nc = omnigen::models::NS::nc, nw = omnigen::models::NS::nw;                              \
    static constexpr const char* spec = SPEC_PATH;                                                                \
    static constexpr const auto& param_names = omnigen::models::NS::param_names;                                  \
    static constexpr const auto& default_params = omnigen::models::NS::default_params;                            \
    static constexpr const auto& mu_given = omnigen::models::NS::mu_given;                                        \
    static void prepare(const double* p, double* c) { omnigen::models::NS::prepare(p, c); }                       \
    static void forces(const double* x, const double* u, const double* c, double* F) { omnigen::models::NS::contact_forces(x, u, c, F); } \
    static void loads(const double* x, const double* u, const double* c, double* N) { omnigen::models::NS::normal_loads(x, u, c, N); } \
    static void mu(const double* c, double* m) { omnigen::models::NS::friction_coefficients(c, m); }              \
  }

CONTACT_MODEL(contact3, OMNIGEN_SOURCE_DIR "/tests/data/contact3.yaml");
CONTACT_MODEL(contact4, OMNIGEN_SOURCE_DIR "/tests/data/contact4.yaml");
CONTACT_MODEL(borisov2015_mecanum, OMNIGEN_SOURCE_DIR "/specs/borisov2015_mecanum.yaml");
CONTACT_MODEL(zeidis2019, OMNIGEN_SOURCE_DIR "/specs/zeidis2019.yaml");
CONTACT_MODEL(kiwi3, OMNIGEN_SOURCE_DIR "/specs/kiwi3.yaml");
CONTACT_MODEL(hex6, OMNIGEN_SOURCE_DIR "/specs/hex6.yaml");

using V3 = Eigen::Vector3d;

// The spec at parameter values p: the first-principles vehicle plus what only the contact needs.
struct Vehicle {
  FcVehicle fc;
  double g = 0, hc = 0;
  std::vector<double> mu;
};

template <class M>
Vehicle vehicle_at(const std::vector<double>& p) {
  const omnigen::Spec spec = omnigen::parse_spec_file(M::spec);
  GiNaC::exmap values;
  for (int k = 0; k < M::np; ++k) values[sym(M::param_names[static_cast<size_t>(k)])] = p[static_cast<size_t>(k)];
  Vehicle v;
  v.fc = {evaluate(spec.platform.mass.value, values), evaluate(spec.platform.inertia.value, values),
          evaluate(spec.platform.com_x.value, values), evaluate(spec.platform.com_y.value, values), {}};
  for (const auto& w : spec.wheels) {
    v.fc.wheels.push_back({evaluate(w.x.value, values), evaluate(w.y.value, values), evaluate(w.drive_x, values),
                           evaluate(w.drive_y, values), evaluate(w.roller_x, values), evaluate(w.roller_y, values),
                           evaluate(w.radius.value, values), evaluate(w.mass.value, values),
                           evaluate(w.inertia_axial.value, values), evaluate(w.inertia_diametral.value, values)});
    v.mu.push_back(w.mu_given ? evaluate(w.mu.value, values) : 0.0);
  }
  v.g = evaluate(spec.gravity.value, values);
  v.hc = evaluate(spec.platform.com_height.value, values);
  return v;
}

double total_mass(const FcVehicle& v) {
  double m = v.m0;
  for (const auto& w : v.wheels) m += w.mass;
  return m;
}

template <class M>
void check_newton_euler() {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x = {U(rng), U(rng), 3 * U(rng), 2 * U(rng), 2 * U(rng), 3 * U(rng)}, u, p;
    for (int i = 0; i < M::nu; ++i) u.push_back(U(rng));
    for (int k = 0; k < M::np; ++k) p.push_back(M::default_params[static_cast<size_t>(k)] * (1 + (trial % 2) * 0.2 * U(rng)));
    std::vector<double> c(M::nc), F(2 * M::nw), N(M::nw), mu(M::nw);
    M::prepare(p.data(), c.data());
    M::forces(x.data(), u.data(), c.data(), F.data());
    M::loads(x.data(), u.data(), c.data(), N.data());
    M::mu(c.data(), mu.data());
    const Vehicle veh = vehicle_at<M>(p);
    const FcVehicle& v = veh.fc;
    const FcState st{x[0], x[1], x[2], x[3], x[4], x[5]};
    const FcResult ref = fullcoord_solve(v, st, u);
    INFO("model ", M::spec, " trial ", trial);

    // World-frame kinematics of a point at body position (px, py) and height pz.
    const double cp = std::cos(x[2]), sp = std::sin(x[2]), w = x[5], wd = ref.phidd;
    auto world = [&](double px, double py, double pz) { return V3(cp * px - sp * py, sp * px + cp * py, pz); };
    auto accel = [&](double px, double py) {  // (xdd, ydd) + phidd e_z x R rho - phid^2 R rho
      const V3 r = world(px, py, 0);
      return V3(ref.xdd - wd * r.y() - w * w * r.x(), ref.ydd + wd * r.x() - w * w * r.y(), 0);
    };
    struct Body { double m, px, py, pz; };
    std::vector<Body> bodies = {{v.m0, v.cx, v.cy, veh.hc}};
    for (const auto& wh : v.wheels) bodies.push_back({wh.mass, wh.x, wh.y, wh.radius});
    const double mt = total_mass(v);
    V3 C = V3::Zero();
    for (const auto& b : bodies) C += b.m * world(b.px, b.py, b.pz) / mt;

    // Forces: the multipliers, and their sum against m a.
    double fscale = 0, ferr = 0;
    V3 sumF = V3::Zero(), ma = V3::Zero();
    for (int i = 0; i < M::nw; ++i) {
      const FcWheel& wh = v.wheels[static_cast<size_t>(i)];
      const double an = std::hypot(wh.a_x, wh.a_y);
      const double Fx = -ref.multipliers[static_cast<size_t>(i)] * wh.a_x / an, Fy = -ref.multipliers[static_cast<size_t>(i)] * wh.a_y / an;
      fscale = std::max({fscale, std::abs(Fx), std::abs(Fy)});
      ferr = std::max({ferr, std::abs(F[2 * i] - Fx), std::abs(F[2 * i + 1] - Fy)});
      sumF += world(F[2 * i], F[2 * i + 1], 0);
    }
    for (const auto& b : bodies) ma += b.m * accel(b.px, b.py);
    // 1e-9: both sides are double evaluations of exact formulas; their rounding is at the 1e-14 level.
    CHECK(ferr <= 1e-9 * fscale);
    const double mscale = std::max(ma.norm(), fscale);
    CHECK((sumF - ma).norm() <= 1e-9 * mscale);

    // Loads: vertical balance and the moments about the vehicle's centre of mass.
    double sumN = 0;
    for (double n : N) sumN += n;
    CHECK(std::abs(sumN - mt * veh.g) <= 1e-9 * mt * veh.g);
    V3 moment = V3::Zero(), hdot = V3::Zero();
    double scale = 0;
    for (int i = 0; i < M::nw; ++i) {
      const FcWheel& wh = v.wheels[static_cast<size_t>(i)];
      const V3 arm = world(wh.x, wh.y, 0) - C;
      const V3 term = arm.cross(world(F[2 * i], F[2 * i + 1], 0) + V3(0, 0, N[static_cast<size_t>(i)]));
      moment += term;
      scale = std::max(scale, term.norm());
    }
    for (const auto& b : bodies) {
      const V3 term = (world(b.px, b.py, b.pz) - C).cross(b.m * accel(b.px, b.py));
      hdot += term;
      scale = std::max(scale, term.norm());
    }
    hdot.z() += v.I0_com * wd;
    for (int i = 0; i < M::nw; ++i) {
      const FcWheel& wh = v.wheels[static_cast<size_t>(i)];
      const double tn = std::hypot(wh.tau_x, wh.tau_y);
      const V3 axle = world(-wh.tau_y / tn, wh.tau_x / tn, 0);  // n_i = e_z x tau_i, turning with the body
      const double rate = ref.psidot[static_cast<size_t>(i)], acc = ref.psidd[static_cast<size_t>(i)];
      hdot += wh.I_axial * (acc * axle + rate * V3(0, 0, w).cross(axle)) + V3(0, 0, wh.I_diam * wd);
    }
    scale = std::max(scale, hdot.norm());
    CHECK((moment - hdot).norm() <= 1e-9 * scale);

    // More than three wheels: the loads of equal vertical stiffnesses are linear in the contact positions, i.e.
    // N lies in the row space of A = [1; x_i; y_i].
    Eigen::MatrixXd A(3, M::nw);
    Eigen::VectorXd Nv(M::nw);
    for (int i = 0; i < M::nw; ++i) {
      A.col(i) << 1, v.wheels[static_cast<size_t>(i)].x, v.wheels[static_cast<size_t>(i)].y;
      Nv(i) = N[static_cast<size_t>(i)];
    }
    const Eigen::VectorXd proj = A.transpose() * (A * A.transpose()).ldlt().solve(A * Nv);
    CHECK((Nv - proj).norm() <= 1e-9 * Nv.norm());
    for (int i = 0; i < M::nw; ++i) CHECK(mu[static_cast<size_t>(i)] == doctest::Approx(veh.mu[static_cast<size_t>(i)]).epsilon(1e-15));
  }
}

}  // namespace

TEST_CASE("contact forces are the first-principles multipliers; forces and loads satisfy Newton-Euler") {
  check_newton_euler<contact3_contact>();
  check_newton_euler<contact4_contact>();
  check_newton_euler<borisov2015_mecanum_contact>();
  check_newton_euler<zeidis2019_contact>();
  check_newton_euler<kiwi3_contact>();
  check_newton_euler<hex6_contact>();
}

TEST_CASE("at rest the loads follow the lever rule") {
  const std::vector<double> x = {0.3, -0.2, 0.7, 0, 0, 0};
  SUBCASE("three wheels: the barycentric coordinates of the centre of mass") {
    using M = contact3_contact;
    const std::vector<double> p(M::default_params.begin(), M::default_params.end());
    const std::vector<double> u(M::nu, 0.0);
    std::vector<double> c(M::nc), N(M::nw);
    M::prepare(p.data(), c.data());
    M::loads(x.data(), u.data(), c.data(), N.data());
    const Vehicle veh = vehicle_at<M>(p);
    const FcVehicle& v = veh.fc;
    const double mt = total_mass(v);
    double gx = v.m0 * v.cx, gy = v.m0 * v.cy;
    for (const auto& w : v.wheels) gx += w.mass * w.x, gy += w.mass * w.y;
    gx /= mt;
    gy /= mt;
    // N_i / W = area of the triangle (CoM, the other two wheels) / area of the wheel triangle.
    auto area = [](double ax, double ay, double bx, double by, double cx, double cy) {
      return 0.5 * ((bx - ax) * (cy - ay) - (cx - ax) * (by - ay));
    };
    const auto& w = v.wheels;
    const double total = area(w[0].x, w[0].y, w[1].x, w[1].y, w[2].x, w[2].y);
    const double W = mt * veh.g;
    CHECK(N[0] == doctest::Approx(W * area(gx, gy, w[1].x, w[1].y, w[2].x, w[2].y) / total).epsilon(1e-12));
    CHECK(N[1] == doctest::Approx(W * area(w[0].x, w[0].y, gx, gy, w[2].x, w[2].y) / total).epsilon(1e-12));
    CHECK(N[2] == doctest::Approx(W * area(w[0].x, w[0].y, w[1].x, w[1].y, gx, gy) / total).epsilon(1e-12));
    CHECK(veh.g == 9.7);  // surface: {plane: {gravity: g}} reached the loads
  }
  SUBCASE("four wheels on a rectangle: N_i = W/4 (1 + x_c x_i / a^2 + y_c y_i / b^2)") {
    using M = contact4_contact;
    const std::vector<double> p(M::default_params.begin(), M::default_params.end());
    const std::vector<double> u(M::nu, 0.0);
    std::vector<double> c(M::nc), N(M::nw);
    M::prepare(p.data(), c.data());
    M::loads(x.data(), u.data(), c.data(), N.data());
    const Vehicle veh = vehicle_at<M>(p);
    const FcVehicle& v = veh.fc;
    const double mt = total_mass(v), a = v.wheels[0].x, b = v.wheels[0].y;
    // The wheels sit on the corners, so their masses do not move the CoM off the platform's scaled position.
    const double xc = v.m0 * v.cx / mt, yc = v.m0 * v.cy / mt;
    for (int i = 0; i < 4; ++i) {
      const auto& w = v.wheels[static_cast<size_t>(i)];
      CHECK(N[static_cast<size_t>(i)] ==
            doctest::Approx(mt * 9.81 / 4 * (1 + xc * w.x / (a * a) + yc * w.y / (b * b))).epsilon(1e-12));
    }
    CHECK(!M::mu_given[3]);
  }
}
