// Borisov, Kilin & Mamaev 2015, Sec. 3: free motions (mu_i = 0) of vehicles with an offset centre of mass, on the
// generated headers, against the paper's formulas as corrected in docs/findings.md (section 3,
// items 2-4) and the reference tests/data/reference/omni3_free.json.
//
// The test builds its own Sec. 3 frame from the definitions of Eq. (2.3) (Gamma, R, I-hat from the wheel data,
// not from the generator): the origin O' and axes with J r_c + R = 0 and Gamma diagonal (3.1), xi, the case, a1, a2,
// b and omega0 of (3.2)/(3.3). Vehicles: omni3_offset_com (the reference's 3-omniwheel vehicle, case 1) and omni4_x
// with heavy wheels and a far-off centre of mass (case 2; its parameters are runtime values of the header).
//  - the closed forms omega(phi), u1(phi), u2(phi) (case 1 with u1 corrected, case 2 as printed) satisfy the reduced
//    equations identically (GiNaC), the printed case-1 u1 does not; along simulated trajectories they match the
//    simulation (omega to 1e-9 over 100 s), and the reference's constants A, B, C, a1, a2, b, omega0;
//  - E and F of Sec. 3, formed in the test's frame, are conserved to 1e-10 relative over 100 s on every trajectory
//    (test_free_motion.cpp checks the generator's own E and F on other layouts);
//  - trajectory types 1-4: the type predicted from the integrals (sigma1, sigma2 of the bifurcation diagram) is the
//    type observed in the simulation by the paper's definitions (fixed point tangent to the energy ellipsoid;
//    fixed point on omega = 0; asymptotic to omega = 0; periodic with omega of one sign), with the absolute motions:
//    type 1 a rotation about the fixed centre of mass on a circle of radius |xi| (corrected), type 2 a straight line
//    with the corrected velocity, stable with the centre of mass in front; type 3 turns through the finite angle at
//    which omega(phi) vanishes and tends to a straight line (unbounded); type 4 stays in a bounded domain;
//  - ROS2 with the generated jac_x agrees with DOPRI5 on each of these trajectories.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "omni3_offset_com.hpp"
#include "omni4_x.hpp"
#include "support/simulate.hpp"
#include "support/symbolic.hpp"

using namespace omnigen;
using V2 = Eigen::Vector2d;
using M2 = Eigen::Matrix2d;

namespace {

using omni3_offset_com_model = omnigen::models::omni3_offset_com::model;
using omni4_x_model = omnigen::models::omni4_x::model;

const M2 Jm = (M2() << 0, -1, 1, 0).finished();
M2 rot(double a) { return (M2() << std::cos(a), -std::sin(a), std::sin(a), std::cos(a)).finished(); }

// The vehicle as numbers (Borisov Sec. 2): platform mass, yaw inertia about its own centre, centre; per wheel the
// centre r, drive direction tau, roller axis alpha (either sign: it enters Gamma, R, I-hat twice), h, m, I, I-tilde.
struct Wheel {
  V2 r, tau, alpha;
  double h, m, I, It;
};
struct Vehicle {
  double m0, I0c;
  V2 c;
  std::vector<Wheel> wheels;
};

// Sec. 3 frame and reduced parameters.
struct Sec3 {
  double m = 0, Ihat = 0;  // I-hat about O' (the (3,3) entry of the energy in the special frame)
  V2 d, xi;                // O' = O + d (body frame); centre of mass in the special axes
  M2 Q;                    // columns e1', e2' in body axes
  double theta = 0;        // angle of e1' from body x
  double G1 = 0, G2 = 0;   // eigenvalues of Gamma
  int kase = 0;
  double a1 = 0, a2 = 0, b = 0, w0 = 0;

  // Reduced variables (u1, u2, omega) of a body state (x, y, phi, v1, v2, omega).
  Eigen::Vector3d reduced(const Vec& s) const {
    const V2 vp = Q.transpose() * (V2(s(3), s(4)) + s(5) * Jm * d);
    if (kase == 1) return {vp(0) / xi(1), -vp(1) / xi(0), s(5)};
    return {vp(0) / xi(1), -vp(1) / xi(1), s(5)};
  }
  // Body state at rest pose (heading phi) from the velocity of O' in the special axes and omega.
  Vec body_state(const V2& vp, double omega, double phi = 0) const {
    const V2 v = Q * vp - omega * Jm * d;
    return (Vec(6) << 0, 0, phi, v(0), v(1), omega).finished();
  }
  double E(const Vec& s) const {
    const V2 vp = Q.transpose() * (V2(s(3), s(4)) + s(5) * Jm * d);
    return 0.5 * ((G1 + m) * vp(0) * vp(0) + (G2 + m) * vp(1) * vp(1) + Ihat * s(5) * s(5));
  }
  double F(const Vec& s) const {
    const V2 vp = Q.transpose() * (V2(s(3), s(4)) + s(5) * Jm * d);
    return Ihat * s(5) + (G1 + m) * xi(1) * vp(0) - (G2 + m) * xi(0) * vp(1);
  }
  // The integrals in reduced form: f = a1 u1 + a2 u2 + b omega (case 2: a1 u1 + b omega), h = E in reduced form.
  double f(const Eigen::Vector3d& z) const { return a1 * z(0) + (kase == 1 ? a2 * z(1) : 0) + b * z(2); }
  double h(const Eigen::Vector3d& z) const { return 0.5 * (a1 * z(0) * z(0) + a2 * z(1) * z(1) + b * z(2) * z(2)); }
  // Bifurcation curves: sigma1 (type 1, the lower bound of h) and sigma2 (fixed points on omega = 0).
  double sigma1(double ff) const { return ff * ff / (2 * (kase == 1 ? a1 + a2 + b : a1 + b)); }
  double sigma2(double ff) const { return ff * ff / (2 * (kase == 1 ? a1 + a2 : a1)); }
  V2 com_world(const Vec& s) const { return V2(s(0), s(1)) + rot(s(2)) * (d + Q * xi); }
  V2 origin_world(const Vec& s) const { return V2(s(0), s(1)) + rot(s(2)) * d; }
};

Sec3 section3(const Vehicle& v) {
  Sec3 s;
  double m = v.m0, IO = v.I0c + v.m0 * v.c.squaredNorm();
  V2 mrc = v.m0 * v.c;
  M2 Gamma = M2::Zero();
  for (const Wheel& w : v.wheels) {
    m += w.m;
    IO += w.m * w.r.squaredNorm() + w.It;
    mrc += w.m * w.r;
    const double sh = w.alpha.normalized().dot(w.tau.normalized()) * w.h;  // s_i h_i up to sign
    Gamma += w.I / (sh * sh) * w.alpha.normalized() * w.alpha.normalized().transpose();
  }
  const V2 rc = mrc / m;
  auto R_of = [&](const V2& origin, const M2& axes) {  // m R in the frame at `origin` with `axes`
    V2 mR = V2::Zero();
    for (const Wheel& w : v.wheels) {
      const V2 a = axes.transpose() * w.alpha.normalized(), r = axes.transpose() * (w.r - origin);
      const double sh = w.alpha.normalized().dot(w.tau.normalized()) * w.h;
      mR += w.I / (sh * sh) * (Jm * r).dot(a) * a;
    }
    return mR;
  };
  // Moving O by d leaves Gamma and changes m R by -Gamma J d, and r_c by -d: J (r_c - d) + R - Gamma J d / m = 0.
  const V2 Jd = (M2::Identity() + Gamma / m).lu().solve(Jm * rc + R_of(V2::Zero(), M2::Identity()) / m);
  s.d = -Jm * Jd;
  Eigen::SelfAdjointEigenSolver<M2> es(Gamma);
  // e1' along the larger eigenvalue (as in the reference); for an isotropic Gamma, e2' through the centre of mass.
  s.G1 = es.eigenvalues()(1);
  s.G2 = es.eigenvalues()(0);
  s.Q.col(0) = es.eigenvectors().col(1);
  if (std::abs(s.G1 - s.G2) <= 1e-12 * s.G1) s.Q.col(0) = -Jm * (rc - s.d).normalized();
  s.Q.col(1) = Jm * s.Q.col(0);
  s.theta = std::atan2(s.Q(1, 0), s.Q(0, 0));
  s.xi = s.Q.transpose() * (rc - s.d);
  if (std::abs(s.xi(0)) < 1e-14) s.xi(0) = 0;
  s.m = m;
  // I-hat about O' in the new axes: I about O' (parallel axes through the centre of mass) plus the wheel terms.
  s.Ihat = IO - m * rc.squaredNorm() + m * (rc - s.d).squaredNorm();
  for (const Wheel& w : v.wheels) {
    const V2 a = s.Q.transpose() * w.alpha.normalized(), r = s.Q.transpose() * (w.r - s.d);
    const double sh = w.alpha.normalized().dot(w.tau.normalized()) * w.h;
    s.Ihat += w.I / (sh * sh) * std::pow((Jm * r).dot(a), 2);
  }
  // (3.1) holds in the new frame: J xi + R' = 0 and Gamma' diagonal.
  const V2 res = Jm * s.xi + R_of(s.d, s.Q) / m;
  CHECK(res.norm() <= 1e-14);
  CHECK(std::abs((s.Q.transpose() * Gamma * s.Q)(0, 1)) <= 1e-14);
  const double G1 = s.G1 + m, G2 = s.G2 + m;
  if (s.xi(0) != 0 && s.xi(1) != 0) {
    s.kase = 1;
    s.a1 = G1 * s.xi(1) / (m * s.xi(0));
    s.a2 = G2 * s.xi(0) / (m * s.xi(1));
    s.b = s.Ihat / (m * s.xi(0) * s.xi(1));
    s.w0 = std::sqrt((s.a1 + s.a2 + s.b) / (s.a1 * s.a2 * s.b));
  } else {
    s.kase = 2;
    s.a1 = G1 / m;
    s.a2 = G2 / m;
    s.b = s.Ihat / (m * s.xi(1) * s.xi(1));
    s.w0 = std::sqrt((s.a1 + s.b) / (s.a1 * s.a2 * s.b));
  }
  return s;
}

// The closed forms of Sec. 3 in phi (omega dt = d phi, phi counted from the start), constants from the start.
struct ClosedForm {
  const Sec3& s;
  double A = 0, B = 0, C = 0;
  ClosedForm(const Sec3& sec, const Eigen::Vector3d& z0) : s(sec) {
    const double a1 = s.a1, a2 = s.a2, b = s.b, w0 = s.w0;
    if (s.kase == 1) {
      C = s.f(z0) / (a1 + a2 + b);
      B = z0(2) - C;
      A = (C - B * b / (a1 + a2) - z0(0)) * (a1 + a2) / (b * a2 * w0);
    } else {
      C = s.f(z0) / (a1 + b);
      B = z0(2) - C;
      A = z0(1) / (w0 * b);
    }
  }
  // (omega, u1, u2) at phi; case 1 with the corrected u1 (a2 omega0 in the A-term) unless `printed`.
  Eigen::Vector3d at(double p, bool printed = false) const {
    const double a1 = s.a1, a2 = s.a2, b = s.b, w0 = s.w0, sn = std::sin(w0 * p), cs = std::cos(w0 * p);
    const double om = C + A * sn + B * cs;
    if (s.kase == 1) {
      const double k = b / (a1 + a2);
      const double u1 = C - A * k * (sn + (printed ? a1 : a2) * w0 * cs) - B * k * (cs - a2 * w0 * sn);
      const double u2 = C - A * k * (sn - a1 * w0 * cs) - B * k * (cs + a1 * w0 * sn);
      return {om, u1, u2};
    }
    return {om, C - b / a1 * (A * sn + B * cs), w0 * b * (A * cs - B * sn)};
  }
  // First phi > 0 in the direction of rotation where omega(phi) = 0 (type 3), or NaN if omega has no zero.
  double first_zero(double sign) const {
    const double rho = std::hypot(A, B);
    if (rho <= std::abs(C)) return NAN;
    // C + rho sin(w0 p + delta) = 0 with sin(delta) = B / rho, cos(delta) = A / rho.
    const double delta = std::atan2(B, A), base = std::asin(-C / rho);
    double best = INFINITY;
    for (int k = -3; k <= 3; ++k)
      for (double root : {base, std::numbers::pi - base}) {
        const double p = (root + 2 * std::numbers::pi * k - delta) / s.w0;
        if (sign * p > 0 && std::abs(p) < std::abs(best)) best = p;
      }
    return best;
  }
};

// A simulated free motion: states at t_k = k dt, k = 0..n.
struct Run {
  std::vector<double> t;
  std::vector<Vec> x;
};

template <class M>
Run free_run(const Prepared<M>& m, const Vec& x0, double T, double dt, bool implicit = false) {
  Run r;
  for (long k = 0; static_cast<double>(k) * dt <= T + 1e-9; ++k) r.t.push_back(static_cast<double>(k) * dt);
  const std::vector<double> u(static_cast<size_t>(M::nu), 0.0);
  r.x = implicit ? test::simulate_ros2(m, u, x0, r.t, 1e-9) : test::simulate_dopri5(m, u, x0, r.t, 1e-13);
  return r;
}

// The type a trajectory of the reduced system is, by the paper's definitions, from what the simulation shows.
int observed_type(const Sec3& s, const Run& r) {
  double wmax = 0, wmin = INFINITY, zdev = 0, zscale = 0;
  bool sign_change = false;
  const Eigen::Vector3d z0 = s.reduced(r.x.front());
  for (const Vec& x : r.x) {
    const Eigen::Vector3d z = s.reduced(x);
    wmax = std::max(wmax, std::abs(z(2)));
    wmin = std::min(wmin, std::abs(z(2)));
    if (z(2) * z0(2) < 0 && std::abs(z(2)) > 1e-9 * std::abs(z0(2))) sign_change = true;  // above the integration noise
    zdev = std::max(zdev, (z - z0).cwiseAbs().maxCoeff());
    zscale = std::max(zscale, z.cwiseAbs().maxCoeff());
  }
  if (wmax == 0) return 2;                           // on the plane omega = 0: a fixed point there
  if (zdev <= 1e-9 * zscale) return 1;               // omega != 0 and nothing changes: the tangent fixed point
  if (sign_change) return 0;                         // omega = 0 is invariant: never observed
  if (std::abs(s.reduced(r.x.back())(2)) <= 1e-6 * wmax) return 3;  // tends to omega = 0
  if (wmin >= 1e-3 * wmax) return 4;                 // keeps away from omega = 0, one sense of rotation
  return 0;
}

// The type the integrals (f, h) predict (bifurcation diagram, Fig. 6 of the paper).
int predicted_type(const Sec3& s, const Eigen::Vector3d& z) {
  const double ff = s.f(z), hh = s.h(z);
  if (z(2) == 0) return 2;
  if (std::abs(hh - s.sigma1(ff)) <= 1e-10 * hh) return 1;
  return hh > s.sigma2(ff) ? 3 : 4;
}

// Largest distance of O' from its start over the first `fraction` of the run.
double reach(const Sec3& s, const Run& r, double fraction) {
  double d = 0;
  const V2 p0 = s.origin_world(r.x.front());
  for (size_t k = 0; k < r.x.size() && r.t[k] <= fraction * r.t.back() + 1e-9; ++k)
    d = std::max(d, (s.origin_world(r.x[k]) - p0).norm());
  return d;
}

// Largest deviations of the simulated omega and (u1, u2) from the closed forms at the simulated heading (phi
// counted from the start), and the largest |u|; `printed` uses the paper's printed u1.
struct CfError {
  double omega = 0, u = 0, u_range = 0;
};
CfError closed_form_error(const Sec3& s, const ClosedForm& cf, const Run& r, bool printed = false) {
  CfError e;
  const double phi0 = r.x.front()(2);
  for (const Vec& x : r.x) {
    const Eigen::Vector3d z = s.reduced(x), c = cf.at(x(2) - phi0, printed);
    e.omega = std::max(e.omega, std::abs(z(2) - c(0)));
    e.u = std::max({e.u, std::abs(z(0) - c(1)), std::abs(z(1) - c(2))});
    e.u_range = std::max({e.u_range, std::abs(z(0)), std::abs(z(1))});
  }
  return e;
}

void check_integrals(const Sec3& s, const Run& r) {
  const double E0 = s.E(r.x.front()), F0 = s.F(r.x.front());
  double dE = 0, dF = 0;
  for (const Vec& x : r.x) {
    dE = std::max(dE, std::abs(s.E(x) - E0));
    dF = std::max(dF, std::abs(s.F(x) - F0));
  }
  CHECK(dE <= 1e-10 * E0);
  // F may be near 0 on some trajectories: relative to the size of its terms.
  CHECK(dF <= 1e-10 * (std::abs(s.Ihat * r.x.front()(5)) + std::sqrt(2 * E0 * (s.G1 + s.m)) * s.xi.norm()));
}

// ROS2 at rtol = atol = 1e-9 over the first T seconds against the DOPRI5 run (rtol 1e-13): a second-order method at
// that tolerance stays within ~1e-7 relative over 20 s here; 1e-6.
template <class M>
void check_ros2(const Prepared<M>& m, const Run& ref, double T) {
  const Run a = free_run(m, ref.x.front(), T, T / 4, true);
  for (size_t k = 0; k < a.t.size(); ++k) {
    const size_t j = static_cast<size_t>(std::lround(a.t[k] / (ref.t[1] - ref.t[0])));
    INFO("ROS2 vs DOPRI5 at t = ", a.t[k]);
    for (int i = 0; i < 6; ++i) CHECK(std::abs(a.x[k](i) - ref.x[j](i)) <= 1e-6 * (1 + std::abs(ref.x[j](i))));
  }
}

Vehicle omni3() {  // omni3_free.json "spec": drive tau = axle x e_z, omniwheels (alpha = tau)
  auto w = [](V2 r, V2 n, double h, double m, double I, double It) {
    const V2 tau(n(1), -n(0));
    return Wheel{r, tau, tau, h, m, I, It};
  };
  return {2.5, 0.03, V2(0.05, 0.02),
          {w(V2(0, 0.16), V2(0, 1), 0.05, 0.4, 0.0005, 0.00026),
           w(V2(-0.14, -0.08), V2(-0.8682431421244592, -0.4961389383568338), 0.05, 0.4, 0.0005, 0.00026),
           w(V2(0.13, -0.075), V2(0.8661855860486003, -0.4997224534895771), 0.04, 0.3, 0.00024, 0.000125)}};
}

// omni4_x (specs/omni4_x.yaml) at the parameters p = (m0, J0, mw, Ja, Jd, r, L, cx).
Vehicle omni4(const std::vector<double>& p) {
  Vehicle v{p[0], p[1], V2(p[7], 0), {}};
  const double L = p[6] * std::sqrt(2.0) / 2;
  const double pos[4][2] = {{L, L}, {-L, L}, {-L, -L}, {L, -L}}, beta[4] = {135, 225, 315, 45};
  for (int i = 0; i < 4; ++i) {
    const V2 tau(std::cos(beta[i] * std::numbers::pi / 180), std::sin(beta[i] * std::numbers::pi / 180));
    v.wheels.push_back({V2(pos[i][0], pos[i][1]), tau, tau, p[5], p[2], p[3], p[4]});
  }
  return v;
}

}  // namespace

TEST_CASE("Borisov Sec. 3 closed forms satisfy the reduced equations (case 1 with u1 corrected, case 2)") {
  using namespace GiNaC;
  const symbol a1("a1"), a2("a2"), b("b"), A("A"), B("B"), C("C"), p("p"), w0("w0");
  const ex sn = sin(w0 * p), cs = cos(w0 * p), om = C + A * sn + B * cs;
  // omega0^2 of each case, substituted after differentiating.
  auto residual_zero = [&](const ex& r, const ex& w0sq) {
    const ex e = expand(r.subs(lst{sin(w0 * p) == symbol("S"), cos(w0 * p) == symbol("K")}));
    const ex reduced = e.subs(pow(w0, 3) == w0 * w0sq).subs(pow(w0, 2) == w0sq);
    return omnigen::test::sym_equal(reduced, 0);
  };
  {  // case 1, (3.2) in phi: a1 u1' = omega - u2, a2 u2' = -(omega - u1), b omega' = -(u1 - u2)
    const ex k = b / (a1 + a2), w0sq = (a1 + a2 + b) / (a1 * a2 * b);
    const ex u1 = C - A * k * (sn + a2 * w0 * cs) - B * k * (cs - a2 * w0 * sn);
    const ex u1_printed = C - A * k * (sn + a1 * w0 * cs) - B * k * (cs - a2 * w0 * sn);
    const ex u2 = C - A * k * (sn - a1 * w0 * cs) - B * k * (cs + a1 * w0 * sn);
    CHECK(residual_zero(a1 * u1.diff(p) - (om - u2), w0sq));
    CHECK(residual_zero(a2 * u2.diff(p) + (om - u1), w0sq));
    CHECK(residual_zero(b * om.diff(p) + (u1 - u2), w0sq));
    CHECK_FALSE(residual_zero(a1 * u1_printed.diff(p) - (om - u2), w0sq));
    CHECK_FALSE(residual_zero(b * om.diff(p) + (u1_printed - u2), w0sq));
    // The integrals: F = (a1 + a2 + b) C, 2E = (a1 + a2 + b)(C^2 + b (A^2 + B^2)/(a1 + a2)).
    CHECK(residual_zero(a1 * u1 + a2 * u2 + b * om - (a1 + a2 + b) * C, w0sq));
    const ex twoE = a1 * u1 * u1 + a2 * u2 * u2 + b * om * om - (a1 + a2 + b) * (C * C + b * (A * A + B * B) / (a1 + a2));
    CHECK(residual_zero(expand(twoE).subs(lst{pow(sin(w0 * p), 2) == 1 - pow(cos(w0 * p), 2)}), w0sq));
  }
  {  // case 2, (3.3) in phi: a1 u1' = -u2, a2 u2' = -(omega - u1), b omega' = u2
    const ex w0sq = (a1 + b) / (a1 * a2 * b);
    const ex u1 = C - b / a1 * (A * sn + B * cs), u2 = w0 * b * (A * cs - B * sn);
    CHECK(residual_zero(a1 * u1.diff(p) + u2, w0sq));
    CHECK(residual_zero(a2 * u2.diff(p) + (om - u1), w0sq));
    CHECK(residual_zero(b * om.diff(p) - u2, w0sq));
    CHECK(residual_zero(a1 * u1 + b * om - (a1 + b) * C, w0sq));
    const ex twoE = a1 * u1 * u1 + a2 * u2 * u2 + b * om * om - (a1 + b) * (C * C + b * (A * A + B * B) / a1);
    CHECK(residual_zero(expand(twoE).subs(lst{pow(sin(w0 * p), 2) == 1 - pow(cos(w0 * p), 2)}), w0sq));
  }
}

TEST_CASE("Borisov Sec. 3 case 1 (omni3_offset_com): the reference frame, constants and omega(phi) over 100 s") {
  const Sec3 s = section3(omni3());
  REQUIRE(s.kase == 1);
  // omni3_free.json: section3_frame and case1 (first-principles model, its own frame construction).
  CHECK(s.G1 == doctest::Approx(0.29923177203011125).epsilon(1e-10));
  CHECK(s.G2 == doctest::Approx(0.2507682279698886).epsilon(1e-10));
  CHECK(std::remainder(s.theta - -0.5337079758183649, std::numbers::pi) == doctest::Approx(0).epsilon(1e-10));
  CHECK(s.d(0) == doctest::Approx(0.025665056935038424).epsilon(1e-10));
  CHECK(s.d(1) == doctest::Approx(0.016390617146060656).epsilon(1e-10));
  // xi is defined up to a rotation of the axes by pi (a1, a2, b, u1, u2 do not change).
  const double sgn = s.xi(0) > 0 ? 1 : -1;
  CHECK(sgn * s.xi(0) == doctest::Approx(0.0036622903505375026).epsilon(1e-9));
  CHECK(sgn * s.xi(1) == doctest::Approx(0.0023233970396192272).epsilon(1e-9));
  CHECK(s.Ihat == doctest::Approx(0.07538447968332929).epsilon(1e-10));
  CHECK(s.a1 == doctest::Approx(0.6871431299962305).epsilon(1e-9));
  CHECK(s.a2 == doctest::Approx(1.6860646385644764).epsilon(1e-9));
  CHECK(s.b == doctest::Approx(2460.9525295966414).epsilon(1e-9));
  CHECK(s.w0 == doctest::Approx(0.9294982779907734).epsilon(1e-9));

  const Prepared<omni3_offset_com_model> m;
  // Reference initial condition: body velocity of O = (0.4, -0.25), omega = 2.
  const Vec x0 = (Vec(6) << 0, 0, 0, 0.4, -0.25, 2.0).finished();
  const Eigen::Vector3d z0 = s.reduced(x0);
  const ClosedForm cf(s, z0);
  CHECK(cf.A == doctest::Approx(-0.08038622079835914).epsilon(1e-8));
  CHECK(cf.B == doctest::Approx(-0.04521650153251411).epsilon(1e-8));
  CHECK(cf.C == doctest::Approx(2.045216501532514).epsilon(1e-10));
  CHECK(s.f(z0) == doctest::Approx(5038.03444670906).epsilon(1e-9));   // normalised_F
  CHECK(s.h(z0) == doctest::Approx(16016.417745032151).epsilon(1e-9));  // normalised_E
  // F = (a1 + a2 + b) C and 2E = (a1 + a2 + b)(C^2 + b (A^2 + B^2)/(a1 + a2)) at the start.
  CHECK(2 * s.h(z0) == doctest::Approx((s.a1 + s.a2 + s.b) * (cf.C * cf.C + s.b / (s.a1 + s.a2) * (cf.A * cf.A + cf.B * cf.B))).epsilon(1e-12));
  CHECK(predicted_type(s, z0) == 4);  // the reference: "type 4 (periodic, omega never 0)"

  const Run r = free_run(m, x0, 100, 0.1);
  check_integrals(s, r);
  // omega ~ 2 rad/s over 200 rad of heading; u1, u2 range over +-180 (reference: 1.6e-11 and 1.9e-9).
  const CfError e = closed_form_error(s, cf, r), e_printed = closed_form_error(s, cf, r, true);
  CHECK(e.omega <= 1e-9);
  CHECK(e.u <= 1e-9 * e.u_range);
  // The printed u1 is off by tens: findings_evidence.json "B case1 u1" gives 77.398 as its largest error (the
  // maximum over our 0.1 s samples can only be a little smaller).
  CHECK(e_printed.u == doctest::Approx(77.39787564949108).epsilon(1e-3));
  CHECK(observed_type(s, r) == 4);
  CHECK(reach(s, r, 1.0) <= 1.05 * reach(s, r, 0.5));  // bounded: the path stays in a ring
  check_ros2(m, r, 20);
}

TEST_CASE("Borisov Sec. 3 trajectory types 1-4 (Fig. 7), case 1 (omni3_offset_com) and case 2 (omni4_x)") {
  // omni4_x with heavy ring-like wheels (1.5 kg, axial inertia m r^2, the most a wheel of radius r can have) and the
  // platform's centre of mass 0.1 m ahead: Gamma large enough against m for a far-off xi.
  const std::vector<double> p4 = {2.0, 0.12, 1.5, 2.4e-3, 1.2e-3, 0.04, 0.2, 0.1};  // m0, J0, mw, Ja, Jd, r, L, cx
  const Prepared<omni3_offset_com_model> m3;
  const Prepared<omni4_x_model> m4(p4.data());
  const Sec3 s3 = section3(omni3()), s4 = section3(omni4(p4));
  REQUIRE(s3.kase == 1);
  REQUIRE(s4.kase == 2);
  for (int k = 0; k < 2; ++k) {
    const Sec3& s = k == 0 ? s3 : s4;
    INFO("case ", s.kase);
    auto run = [&](const Vec& x0, double T, double dt) { return k == 0 ? free_run(m3, x0, T, dt) : free_run(m4, x0, T, dt); };
    auto ros2 = [&](const Run& r, double T) { k == 0 ? check_ros2(m3, r, T) : check_ros2(m4, r, T); };
    const V2 xi_hat = s.xi.normalized();

    {  // Type 1: v' = -Omega J xi, the point of contact of the F-plane with the energy ellipsoid.
      const double Om = 2;
      const V2 V = -Om * Jm * s.xi;
      const Vec x0 = s.body_state(V, Om);
      const Eigen::Vector3d z0 = s.reduced(x0);
      CHECK(predicted_type(s, z0) == 1);
      const Run r = run(x0, 20, 0.05);
      check_integrals(s, r);
      CHECK(observed_type(s, r) == 1);
      // A rotation about the fixed centre of mass: O' on the circle of radius |V| / |Omega| = |xi| (corrected; the
      // printed |V|^2 / Omega^2 is not |xi|), at the angle phi'(t) - pi/2 (corrected from pi/2 + phi'(t)).
      const V2 C0 = s.com_world(r.x.front());
      CHECK(V.norm() / Om == doctest::Approx(s.xi.norm()).epsilon(1e-12));
      CHECK(std::abs(V.squaredNorm() / (Om * Om) - s.xi.norm()) > 0.5 * s.xi.norm());
      if (k == 0) CHECK(s.xi.norm() == doctest::Approx(0.004337112451314987).epsilon(1e-10));  // "B Sec.3 type1"
      double dc = 0, dp = 0;
      for (const Vec& x : r.x) {
        dc = std::max(dc, (s.com_world(x) - C0).norm());
        const V2 predicted = C0 + rot(x(2) + s.theta - std::numbers::pi / 2) * (V / Om);
        dp = std::max(dp, (s.origin_world(x) - predicted).norm());
      }
      CHECK(dc <= 1e-10);
      CHECK(dp <= 1e-10);
      ros2(r, 20);
    }
    {  // Type 2: omega = 0, heading phi'0 = 0.7: a straight line with the corrected velocity (FINDINGS item 4).
      const V2 V(0.3, -0.2);
      const double phi0 = 0.7;
      const Vec x0 = s.body_state(V, 0, phi0 - s.theta);
      CHECK(predicted_type(s, s.reduced(x0)) == 2);
      const Run r = run(x0, 10, 0.5);
      CHECK(observed_type(s, r) == 2);
      const V2 Vw(V(0) * std::cos(phi0) - V(1) * std::sin(phi0), V(0) * std::sin(phi0) + V(1) * std::cos(phi0));
      const V2 Vprinted(V(0) * std::cos(phi0) + V(1) * std::sin(phi0), -V(0) * std::sin(phi0) + V(1) * std::cos(phi0));
      double dl = 0;
      for (size_t j = 0; j < r.x.size(); ++j) dl = std::max(dl, (s.origin_world(r.x[j]) - s.origin_world(x0) - Vw * r.t[j]).norm());
      CHECK(dl <= 1e-10);
      CHECK((Vw - Vprinted).norm() > 0.1);
      if (k == 0) {  // the numbers of findings_evidence.json "B Sec.3 type2" (phi0 = 0.7, V = (0.3, -0.2))
        CHECK(Vw(0) == doctest::Approx(0.3582961936328848).epsilon(1e-14));
        CHECK(Vw(1) == doctest::Approx(0.04029686871440957).epsilon(1e-14));
        CHECK(Vprinted(0) == doctest::Approx(0.10060911873780837).epsilon(1e-14));
      }
      // Stable when the centre of mass is in front (v . xi > 0: a small omega dies out), unstable behind. Linearised,
      // omega' = -m (v . xi) omega / I-hat: run for three e-folding times (e^3 = 20).
      const double speed = 1, T_s = 3 * s.Ihat / (s.m * speed * s.xi.norm()), w_small = 1e-3;
      const Run ahead = run(s.body_state(speed * xi_hat, w_small), T_s, T_s);
      const Run behind = run(s.body_state(-speed * xi_hat, w_small), T_s, T_s);
      CHECK(std::abs(ahead.x.back()(5)) < 0.2 * w_small);
      CHECK(std::abs(behind.x.back()(5)) > 5 * w_small);
    }
    {  // Type 3: fast along xi (centre of mass in front) with a little rotation, h above sigma2: twice the first speed
      // of 1, 1.5, 2.25, ... m/s whose integrals lie there.
      const double Om = 0.5;
      double sp = 1;
      while (predicted_type(s, s.reduced(s.body_state(sp * xi_hat, Om))) != 3) sp *= 1.5;
      const Vec x0 = s.body_state(2 * sp * xi_hat + 0.5 * Jm * xi_hat, Om);
      const Eigen::Vector3d z0 = s.reduced(x0);
      CHECK(predicted_type(s, z0) == 3);
      const double T = 40;
      const Run r = run(x0, T, 0.1);
      check_integrals(s, r);
      CHECK(observed_type(s, r) == 3);
      // The heading turns through the finite angle where omega(phi) first vanishes (closed form) ...
      const ClosedForm cf(s, z0);
      const CfError e = closed_form_error(s, cf, r);
      CHECK(e.omega <= 1e-9);
      CHECK(e.u <= 1e-9 * e.u_range);
      const double turn = cf.first_zero(z0(2) > 0 ? 1 : -1);
      REQUIRE(std::isfinite(turn));
      CHECK(std::abs(r.x.back()(2) - x0(2) - turn) <= 1e-6);
      // ... and the motion becomes rectilinear and uniform: the path is unbounded.
      CHECK(reach(s, r, 1.0) > 1.8 * reach(s, r, 0.5));
      ros2(r, 20);
    }
    {  // Type 4: spinning about O' (v' = 0): h below sigma2, omega of one sign, a bounded path.
      const Vec x0 = s.body_state(V2::Zero(), 2.0);
      const Eigen::Vector3d z0 = s.reduced(x0);
      CHECK(predicted_type(s, z0) == 4);
      const Run r = run(x0, 100, 0.1);
      check_integrals(s, r);
      CHECK(observed_type(s, r) == 4);
      const ClosedForm cf(s, z0);
      const CfError e = closed_form_error(s, cf, r);
      CHECK(e.omega <= 1e-9);
      CHECK(e.u <= 1e-9 * e.u_range);
      CHECK(std::isnan(cf.first_zero(1)));
      CHECK(reach(s, r, 1.0) <= 1.05 * reach(s, r, 0.5));
      ros2(r, 20);
    }
  }
}
