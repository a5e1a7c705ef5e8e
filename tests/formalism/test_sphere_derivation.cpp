// The sphere instance of the quasi-velocity derivation (SO(3), Borisov Sec. 5):
//  - symbolically, for a general layout (every quantity a symbol), S = I-hat, the momentum map = J-hat, the drift,
//    the input matrix, the constraints and the reactions are those of Eq. (5.1)-(5.2) typed in here;
//  - numerically, at random layouts (inside and outside, tilted rollers), states, torques and with gravity, the
//    derived equations agree with an independent Newton-Euler model (support/sphere_newton_euler.hpp).
#include <doctest/doctest.h>

#include <cstdio>
#include <random>
#include <string>

#include "formalism/sphere.hpp"
#include "spec/spec.hpp"
#include "support/sphere_newton_euler.hpp"
#include "support/sphere_spec_text.hpp"
#include "support/symbolic.hpp"
#include "symbolic/symbols.hpp"

using namespace omnigen;
using GiNaC::ex;
using GiNaC::matrix;

namespace {

Ex3 cross(const Ex3& a, const Ex3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
ex dot(const Ex3& a, const Ex3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
ex s(const std::string& n) { return sym(n); }

// A layout of three wheels with every inertia, mass, wheel radius, the sphere's radius and g symbolic, the platform's
// first moment and full inertia tensor symbolic, and centres, axles and roller axes generic exact rationals (not
// unit, not tangent: the identities hold for any vectors). The axles are not unit vectors, so the check below
// writes the paper's J_i n_i as I_i n_i and J_i as (n_i, I_i n_i): Eq. 5.2 is the case |n_i| = 1 of it. (Fully
// symbolic vectors made GiNaC's normal() take minutes.)
SphereGeometry symbolic_layout(bool inside) {
  SphereGeometry g;
  g.name = "general";
  g.inside = inside;
  g.R = s("R");
  g.g = s("g");
  g.platform_mass = s("m0");
  g.platform_moment = {s("p1"), s("p2"), s("p3")};
  const char* ij[3][3] = {{"A11", "A12", "A13"}, {"A12", "A22", "A23"}, {"A13", "A23", "A33"}};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) g.platform_inertia(i, j) = s(ij[i][j]);
  for (int k = 1; k <= 3; ++k) {
    const std::string K = std::to_string(k);
    SphereWheelGeometry w;
    w.name = "w" + K;
    auto q = [&](int a, int b) { return ex(GiNaC::numeric(a + 7 * k, b + 3 * k)); };
    w.r = {q(3, 11), q(-5, 13), q(7, 9)};
    w.n = {q(-2, 7), q(9, 17), q(4, 5)};
    w.alpha = {q(6, 19), q(-1, 3), q(5, 23)};
    w.radius = s("h" + K);
    w.mass = s("m" + K);
    w.inertia_axial = s("J" + K);
    w.inertia_diametral = s("Jt" + K);
    g.wheels.push_back(w);
  }
  return g;
}

matrix outer(const Ex3& a, const Ex3& b) {
  matrix M(3, 3);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) M(i, j) = a[i] * b[j];
  return M;
}

bool equal(const matrix& A, const matrix& B) {
  for (unsigned i = 0; i < A.rows(); ++i)
    for (unsigned j = 0; j < A.cols(); ++j)
      if (!test::sym_equal(A(i, j), B(i, j))) return false;
  return true;
}

}  // namespace

TEST_CASE("sphere: the derived equations are Borisov Eq. (5.2), inertias, radii and gravity symbolic") {
  for (bool inside : {true, false}) {
    INFO("side: " << (inside ? "inside" : "outside"));
    const SphereGeometry geo = symbolic_layout(inside);
    const SphereEquations eq = derive_sphere(build_sphere_vehicle(geo));
    const int sigma = inside ? 1 : -1;
    const Ex3 w = {s("omega1"), s("omega2"), s("omega3")}, gam = {s("gamma1"), s("gamma2"), s("gamma3")};

    // Eq. (5.1): I = I0 + sum m_i (r_i^2 E - r_i r_i^T) + I_i, the wheel tensor I_i with I_i n_i = J_i n_i.
    matrix I = geo.platform_inertia;
    Ex3 mr0 = geo.platform_moment;
    matrix Ihat(3, 3), Jhat(3, 3), G(3, 3), L(3, 3);
    std::vector<Ex3> Jn;   // J_i n_i = I_i n_i
    std::vector<ex> Jax;   // J_i = (n_i, I_i n_i)
    for (const auto& wg : geo.wheels) {
      matrix Iw(3, 3);
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j)
          Iw(i, j) = wg.inertia_diametral * (i == j) + (wg.inertia_axial - wg.inertia_diametral) * wg.n[i] * wg.n[j];
      Ex3 k;
      for (unsigned i = 0; i < 3; ++i) k[i] = Iw(i, 0) * wg.n[0] + Iw(i, 1) * wg.n[1] + Iw(i, 2) * wg.n[2];
      Jn.push_back(k);
      Jax.push_back(dot(wg.n, k));
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) I(i, j) += wg.mass * ((i == j) * dot(wg.r, wg.r) - wg.r[i] * wg.r[j]) + Iw(i, j);
      for (unsigned k = 0; k < 3; ++k) mr0[k] += wg.mass * wg.r[k];
    }
    Ihat = I;
    Jhat = I;
    for (unsigned i = 0; i < 3; ++i) {
      const auto& wg = geo.wheels[i];
      // s_i = (n_i x r_i, alpha_i)/R as the paper defines it for the inside; sigma times that outside.
      const ex si = sigma * dot(cross(wg.n, wg.r), wg.alpha) / geo.R, hi = wg.radius, Ji = Jax[i];
      const Ex3 rho = cross(wg.r, wg.alpha), Jni = Jn[i];
      Ihat = Ihat.add(outer(rho, rho).mul_scalar(Ji / (si * si * hi * hi)))
                 .sub(outer(rho, Jni).add(outer(Jni, rho)).mul_scalar(1 / (si * hi)));
      Jhat = Jhat.sub(outer(Jni, rho).mul_scalar(1 / (si * hi)));
      for (unsigned k = 0; k < 3; ++k) {
        G(k, i) = -rho[k] / (si * hi);                  // - sum mu_i rho_i, mu_i = M_i / (s_i h_i)
        L(i, k) = Jni[k] - Ji * rho[k] / (si * hi);     // lambda_i = J_i ((omegadot, n_i) + psi_i'') - M_i
      }
      // f_i = psi_i' + (omega, rho_i) / (s_i h_i)
      CHECK(test::sym_equal(eq.vehicle.constraints[i], eq.vehicle.wheels[i].rate + dot(w, rho) / (si * hi)));
    }
    CHECK(equal(eq.qv.S, Ihat));
    CHECK(equal(eq.qv.P, Jhat));
    CHECK(equal(eq.qv.G, G));
    CHECK(equal(eq.qv.L, L));
    // Drift: - omega x J-hat omega - g m r0 x gamma.
    matrix Jw = Jhat.mul(matrix(3, 1, GiNaC::lst{w[0], w[1], w[2]}));
    const Ex3 jw = {Jw(0, 0), Jw(1, 0), Jw(2, 0)};
    const Ex3 wxj = cross(w, jw), rxg = cross(mr0, gam);
    for (unsigned k = 0; k < 3; ++k) CHECK(test::sym_equal(eq.qv.X0(k, 0), -wxj[k] - geo.g * rxg[k]));
    // Poisson: gammadot = gamma x omega; E = (I-hat omega, omega)/2.
    const Ex3 gxw = cross(gam, w);
    for (unsigned k = 0; k < 3; ++k) CHECK(test::sym_equal(eq.poisson[k], gxw[k]));
    ex E = 0;
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j) E += Ihat(i, j) * w[i] * w[j] / 2;
    CHECK(test::sym_equal(eq.qv.energy, E));
  }
}

namespace {

double value(const ex& e, const GiNaC::exmap& at) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(at))).to_double(); }

}  // namespace

TEST_CASE("sphere: derived equations agree with a Newton-Euler model at random layouts, states and torques, with gravity") {
  std::mt19937_64 rng(20151);
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  double worst = 0, worst_rate = 0, worst_lambda = 0, worst_energy = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const ne::Vehicle v = ne::random_vehicle(rng, 3 + trial % 3, trial % 2 == 0);
    const Spec spec = parse_spec_string(ne::spec_text(v), "random_sphere.yaml");
    const SphereEquations eq = derive_sphere(spec);
    for (int k = 0; k < 3; ++k) {
      const ne::V3 omega(U(-2, 2), U(-2, 2), U(-2, 2));
      const ne::V3 gamma = ne::V3(U(-1, 1), U(-1, 1), U(-1, 1)).normalized();
      std::vector<double> tau;
      for (size_t i = 0; i < v.wheels.size(); ++i) tau.push_back(U(-1, 1));
      const ne::Result ref = ne::solve(v, omega, gamma, tau);

      GiNaC::exmap at;
      for (int a = 0; a < 3; ++a) {
        at[eq.vehicle.omega[a]] = omega(a);
        at[eq.vehicle.gamma[a]] = gamma(a);
      }
      for (size_t i = 0; i < v.wheels.size(); ++i) at[eq.vehicle.wheels[i].torque] = tau[i];
      Eigen::Matrix3d S;
      Eigen::Vector3d f;
      for (unsigned a = 0; a < 3; ++a) {
        ex fa = eq.qv.X0(a, 0);
        for (unsigned i = 0; i < v.wheels.size(); ++i) fa += eq.qv.G(a, i) * eq.vehicle.wheels[i].torque;
        f(a) = value(fa, at);
        for (unsigned b = 0; b < 3; ++b) S(a, b) = value(eq.qv.S(a, b), at);
      }
      const Eigen::Vector3d wdot = S.lu().solve(f);
      const double scale = std::max(1.0, ref.omegadot.norm());
      worst = std::max(worst, (wdot - ref.omegadot).norm() / scale);
      for (unsigned i = 0; i < v.wheels.size(); ++i) {
        ex rate = 0, lam = -eq.vehicle.wheels[i].torque;
        for (unsigned b = 0; b < 3; ++b) {
          rate += eq.qv.B(i, b) * eq.vehicle.omega[b];
          lam += eq.qv.L(i, b) * wdot(b);
        }
        worst_rate = std::max(worst_rate, std::abs(value(rate, at) - ref.rate[i]) / std::max(1.0, std::abs(ref.rate[i])));
        worst_lambda = std::max(worst_lambda, std::abs(value(lam, at) - ref.lambda[i]) / std::max(1.0, std::abs(ref.lambda[i])));
      }
      worst_energy = std::max(worst_energy, std::abs(value(eq.qv.energy, at) - ref.kinetic) / ref.kinetic);
    }
  }
  MESSAGE("sphere vs Newton-Euler (24 states, 8 layouts): omegadot " << worst << ", rates " << worst_rate << ", reactions "
                                                                     << worst_lambda << ", energy " << worst_energy);
  // Both sides in double precision; the Newton-Euler system mixes kg m^2 and 1e-4 kg m^2 entries.
  CHECK(worst < 1e-11);
  CHECK(worst_rate < 1e-12);
  CHECK(worst_lambda < 1e-11);
  CHECK(worst_energy < 1e-12);
}
