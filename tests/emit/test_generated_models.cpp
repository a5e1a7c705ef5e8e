// The generated headers against independent references:
//  - the first-principles full-coordinate model (tests/support/fullcoord.hpp) for rhs, wheel rates, reactions,
//    energy, at random states, torques and parameter values, for every bundled spec and random layouts n = 3..8;
//  - ceres::Jet derivatives of rhs (and of prepare+rhs for jac_p) and central finite differences for the Jacobians;
//  - an SVD pseudo-inverse of the first-principles torque-to-acceleration map for inverse_dynamics;
//  - the folded-constant header against the symbolic-parameter one.
#include <doctest/doctest.h>

#include <ceres/jet.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "borisov2015_mecanum.hpp"
#include "hex6.hpp"
#include "kiwi3.hpp"
#include "omni4_x.hpp"
#include "random3.hpp"
#include "random4.hpp"
#include "random5.hpp"
#include "random6.hpp"
#include "random7.hpp"
#include "random8.hpp"
#include "random3_chaplygin.hpp"
#include "random4_chaplygin.hpp"
#include "random5_chaplygin.hpp"
#include "random6_chaplygin.hpp"
#include "random7_chaplygin.hpp"
#include "random8_chaplygin.hpp"
#include "zeidis2019_chaplygin.hpp"
#include "zeidis2019_pinv.hpp"
#include "zeidis2019_pinv_nh.hpp"
#include "random3_pinv_nh.hpp"
#include "spec/spec.hpp"
#include "support/fullcoord.hpp"
#include "symbolic/symbols.hpp"
#include "zeidis2019.hpp"
#include "zeidis2019_folded.hpp"

// Each model's own type (emitted by its header) with the spec it was derived from.
struct zeidis2019_ops : omnigen::models::zeidis2019::model { static constexpr const char* spec = OMNIGEN_SOURCE_DIR "/specs/zeidis2019.yaml"; };
struct borisov2015_mecanum_ops : omnigen::models::borisov2015_mecanum::model { static constexpr const char* spec = OMNIGEN_SOURCE_DIR "/specs/borisov2015_mecanum.yaml"; };
struct kiwi3_ops : omnigen::models::kiwi3::model { static constexpr const char* spec = OMNIGEN_SOURCE_DIR "/specs/kiwi3.yaml"; };
struct omni4_x_ops : omnigen::models::omni4_x::model { static constexpr const char* spec = OMNIGEN_SOURCE_DIR "/specs/omni4_x.yaml"; };
struct hex6_ops : omnigen::models::hex6::model { static constexpr const char* spec = OMNIGEN_SOURCE_DIR "/specs/hex6.yaml"; };
struct random3_ops : omnigen::models::random3::model { static constexpr const char* spec = OMNIGEN_SOURCE_DIR "/tests/data/random3.yaml"; };
struct random4_ops : omnigen::models::random4::model { static constexpr const char* spec = OMNIGEN_SOURCE_DIR "/tests/data/random4.yaml"; };
struct random5_ops : omnigen::models::random5::model { static constexpr const char* spec = OMNIGEN_SOURCE_DIR "/tests/data/random5.yaml"; };
struct random6_ops : omnigen::models::random6::model { static constexpr const char* spec = OMNIGEN_SOURCE_DIR "/tests/data/random6.yaml"; };
struct random7_ops : omnigen::models::random7::model { static constexpr const char* spec = OMNIGEN_SOURCE_DIR "/tests/data/random7.yaml"; };
struct random8_ops : omnigen::models::random8::model { static constexpr const char* spec = OMNIGEN_SOURCE_DIR "/tests/data/random8.yaml"; };

// The Chaplygin and pseudo-inverse headers: their Jacobians (jac_p through Chaplygin's P_s) against Jets and
// finite differences; the rest of these models is checked in tests/formalism/test_formalisms_agree.cpp.
template <class M>
struct spec_less : M { static constexpr const char* spec = M::model_name; };
namespace cz = omnigen::models;

namespace {

using omnigen::evaluate;
using omnigen::sym;

// The spec's numbers at parameter values p (in the header's param order), as the first-principles model wants them.
template <class M>
FcVehicle vehicle_at(const std::vector<double>& p) {
  const omnigen::Spec spec = omnigen::parse_spec_file(M::spec);
  GiNaC::exmap values;
  for (int k = 0; k < M::np; ++k) values[sym(M::param_names[static_cast<size_t>(k)])] = p[static_cast<size_t>(k)];
  FcVehicle v{evaluate(spec.platform.mass.value, values), evaluate(spec.platform.inertia.value, values),
              evaluate(spec.platform.com_x.value, values), evaluate(spec.platform.com_y.value, values), {}};
  for (const auto& w : spec.wheels)
    v.wheels.push_back({evaluate(w.x.value, values), evaluate(w.y.value, values), evaluate(w.drive_x, values),
                        evaluate(w.drive_y, values), evaluate(w.roller_x, values), evaluate(w.roller_y, values),
                        evaluate(w.radius.value, values), evaluate(w.mass.value, values),
                        evaluate(w.inertia_axial.value, values), evaluate(w.inertia_diametral.value, values)});
  return v;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// Relative error of a against b, scaled by the largest |b| (components can be exactly zero).
double rel_err(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0;
  for (size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e / std::max(max_abs(b), 1e-300);
}

struct Sample {
  std::vector<double> x, u, p;
};

template <class M>
Sample sample(std::mt19937_64& rng, bool perturb_params) {
  std::uniform_real_distribution<double> U(-1, 1);
  Sample s;
  s.x = {U(rng), U(rng), 3 * U(rng)};  // pose, then the velocities: (v1, v2, omega) or Chaplygin's wheel rates
  for (int i = 3; i < M::nx; ++i) s.x.push_back((i == 5 ? 3 : 2) * U(rng));
  for (int i = 0; i < M::nu; ++i) s.u.push_back(U(rng));
  for (int k = 0; k < M::np; ++k) {
    const double d = M::default_params[static_cast<size_t>(k)];
    s.p.push_back(perturb_params ? d * (1 + 0.2 * U(rng)) : d);
  }
  return s;
}

template <class M>
void check_against_first_principles() {
  std::mt19937_64 rng(42);
  // 1e-12: both sides are double evaluations of exact formulas (ours a few hundred operations, the reference an
  // LU solve of a (2n+3)-square system with one refinement step); their rounding is at the 1e-15 level.
  const double tol = 1e-12;
  for (int trial = 0; trial < 20; ++trial) {
    const Sample s = sample<M>(rng, trial % 2 == 1);
    std::vector<double> c(M::nc), f(M::nx), rates(M::nw), lam(M::nw), E(1);
    M::prepare(s.p.data(), c.data());
    M::rhs(s.x.data(), s.u.data(), c.data(), f.data());
    M::wheel_rates(s.x.data(), c.data(), rates.data());
    M::reactions(s.x.data(), s.u.data(), c.data(), lam.data());
    M::energy(s.x.data(), c.data(), E.data());
    const FcVehicle veh = vehicle_at<M>(s.p);
    const FcState st{s.x[0], s.x[1], s.x[2], s.x[3], s.x[4], s.x[5]};
    const FcResult ref = fullcoord_solve(veh, st, s.u);
    const double c2 = std::cos(s.x[2]), s2 = std::sin(s.x[2]);
    const std::vector<double> f_ref = {s.x[3] * c2 - s.x[4] * s2, s.x[3] * s2 + s.x[4] * c2, s.x[5],
                                       ref.v1dot, ref.v2dot, ref.omegadot};
    INFO("model ", M::spec, " trial ", trial);
    CHECK(rel_err(f, f_ref) <= tol);
    CHECK(rel_err(rates, ref.psidot) <= tol);
    CHECK(rel_err(lam, ref.lambda) <= tol);
    CHECK(std::abs(E[0] - fullcoord_energy(veh, st)) <= tol * fullcoord_energy(veh, st));
  }
}

template <int N>
using Jet = ceres::Jet<double, N>;

// jet_tol, fd_tol: see the callers.
template <class M>
void check_jacobians(double jet_tol = 1e-12, double fd_tol = 1e-6) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const Sample s = sample<M>(rng, true);
    // The outputs start as NaN: every entry must be written (a mostly-zero matrix is cleared by a loop, then
    // written where nonzero), and rel_err's std::max would let a NaN pass.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> c(M::nc), Jx(M::nx * M::nx, nan), Ju(M::nx * M::nu, nan), Jp(M::nx * M::np, nan), f(M::nx, nan),
        J2(M::nx * M::nx, nan);
    M::prepare(s.p.data(), c.data());
    M::jac_x(s.x.data(), s.u.data(), c.data(), Jx.data());
    M::jac_u(s.x.data(), s.u.data(), c.data(), Ju.data());
    M::jac_p(s.x.data(), s.u.data(), s.p.data(), c.data(), Jp.data());
    M::rhs_jac_x(s.x.data(), s.u.data(), c.data(), f.data(), J2.data());
    for (const auto* out : {&Jx, &Ju, &Jp, &f, &J2})
      CHECK(std::all_of(out->begin(), out->end(), [](double v) { return std::isfinite(v); }));
    CHECK(rel_err(J2, Jx) == 0.0);

    // Jets through rhs (x, u) and through prepare + rhs (p); derivatives exact to rounding: 1e-12.
    constexpr int N = M::nx + M::nu + M::np;
    std::vector<Jet<N>> xj(M::nx), uj(M::nu), pj(M::np), cj(M::nc), fj(M::nx);
    for (int i = 0; i < M::nx; ++i) xj[i] = Jet<N>(s.x[i], i);
    for (int i = 0; i < M::nu; ++i) uj[i] = Jet<N>(s.u[i], M::nx + i);
    for (int i = 0; i < M::np; ++i) pj[i] = Jet<N>(s.p[i], M::nx + M::nu + i);
    M::prepare(pj.data(), cj.data());
    M::rhs(xj.data(), uj.data(), cj.data(), fj.data());
    std::vector<double> jx(M::nx * M::nx), ju(M::nx * M::nu), jp(M::nx * M::np);
    for (int i = 0; i < M::nx; ++i) {
      for (int j = 0; j < M::nx; ++j) jx[i * M::nx + j] = fj[i].v[j];
      for (int j = 0; j < M::nu; ++j) ju[i * M::nu + j] = fj[i].v[M::nx + j];
      for (int j = 0; j < M::np; ++j) jp[i * M::np + j] = fj[i].v[M::nx + M::nu + j];
    }
    INFO("model ", std::string(M::spec));
    CHECK(rel_err(Jx, jx) <= jet_tol);
    CHECK(rel_err(Ju, ju) <= jet_tol);
    CHECK(rel_err(Jp, jp) <= jet_tol);

    // Central differences, h = 1e-6 relative: truncation ~h^2 |f'''|, rounding ~eps/h, both below 1e-6 here.
    auto rhs_at = [&](std::vector<double> x, std::vector<double> u, std::vector<double> p) {
      std::vector<double> cc(M::nc), ff(M::nx);
      M::prepare(p.data(), cc.data());
      M::rhs(x.data(), u.data(), cc.data(), ff.data());
      return ff;
    };
    std::vector<double> fdx(M::nx * M::nx), fdp(M::nx * M::np);
    for (int j = 0; j < M::nx; ++j) {
      auto xp = s.x, xm = s.x;
      const double h = 1e-6 * std::max(1.0, std::abs(s.x[j]));
      xp[j] += h;
      xm[j] -= h;
      const auto a = rhs_at(xp, s.u, s.p), b = rhs_at(xm, s.u, s.p);
      for (int i = 0; i < M::nx; ++i) fdx[i * M::nx + j] = (a[i] - b[i]) / (2 * h);
    }
    for (int j = 0; j < M::np; ++j) {
      auto pp = s.p, pm = s.p;
      const double h = 1e-6 * std::abs(s.p[j]) + 1e-12;
      pp[j] += h;
      pm[j] -= h;
      const auto a = rhs_at(s.x, s.u, pp), b = rhs_at(s.x, s.u, pm);
      for (int i = 0; i < M::nx; ++i) fdp[i * M::np + j] = (a[i] - b[i]) / (2 * h);
    }
    CHECK(rel_err(Jx, fdx) <= fd_tol);
    CHECK(rel_err(Jp, fdp) <= fd_tol);
  }
}

template <class M>
void check_inverse_dynamics() {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 10; ++trial) {
    const Sample s = sample<M>(rng, trial % 2 == 1);
    std::vector<double> c(M::nc), f(M::nx), u(M::nu);
    M::prepare(s.p.data(), c.data());
    // Round trip: the torques of rhs(x, u) give back u when n = 3, and accelerations equal to rhs when n > 3.
    M::rhs(s.x.data(), s.u.data(), c.data(), f.data());
    M::inverse_dynamics(s.x.data(), f.data() + 3, c.data(), u.data());
    std::vector<double> f2(M::nx);
    M::rhs(s.x.data(), u.data(), c.data(), f2.data());
    INFO("model ", std::string(M::spec));
    CHECK(rel_err(f2, f) <= 1e-12);
    if (M::nu == 3) CHECK(rel_err(u, s.u) <= 1e-10);
    // Minimum norm: against an SVD pseudo-inverse of the first-principles map tau -> zdot (affine, probed).
    const FcVehicle veh = vehicle_at<M>(s.p);
    const FcState st{s.x[0], s.x[1], s.x[2], s.x[3], s.x[4], s.x[5]};
    const std::vector<double> zero(static_cast<size_t>(M::nu), 0.0);
    const FcResult r0 = fullcoord_solve(veh, st, zero);
    Eigen::MatrixXd A(3, M::nu);
    for (int j = 0; j < M::nu; ++j) {
      std::vector<double> e = zero;
      e[static_cast<size_t>(j)] = 1;
      const FcResult rj = fullcoord_solve(veh, st, e);
      A.col(j) << rj.v1dot - r0.v1dot, rj.v2dot - r0.v2dot, rj.omegadot - r0.omegadot;
    }
    const Eigen::Vector3d target(0.3 * trial - 1, 0.5, -0.7);
    const Eigen::Vector3d rhs_vec = target - Eigen::Vector3d(r0.v1dot, r0.v2dot, r0.omegadot);
    const Eigen::VectorXd tau_ref = A.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(rhs_vec);
    std::vector<double> tau(M::nu);
    M::inverse_dynamics(s.x.data(), target.data(), c.data(), tau.data());
    CHECK(rel_err(tau, std::vector<double>(tau_ref.data(), tau_ref.data() + M::nu)) <= 1e-9);
  }
}

template <class M>
void check_all() {
  check_against_first_principles<M>();
  check_jacobians<M>();
  check_inverse_dynamics<M>();
}

}  // namespace

TEST_CASE("zeidis2019: generated model vs first principles, Jets, finite differences, pseudo-inverse") { check_all<zeidis2019_ops>(); }
TEST_CASE("borisov2015_mecanum: generated model vs references") { check_all<borisov2015_mecanum_ops>(); }
TEST_CASE("kiwi3: generated model vs references") { check_all<kiwi3_ops>(); }
TEST_CASE("omni4_x: generated model vs references") { check_all<omni4_x_ops>(); }
TEST_CASE("hex6: generated model vs references") { check_all<hex6_ops>(); }
TEST_CASE("random layouts n = 3..8: generated models vs references") {
  check_all<random3_ops>();
  check_all<random4_ops>();
  check_all<random5_ops>();
  check_all<random6_ops>();
  check_all<random7_ops>();
  check_all<random8_ops>();
}

TEST_CASE("Chaplygin and pseudo-inverse headers: jac_x, jac_u, jac_p against Jets and finite differences") {
  // Looser than for the quasi-velocity headers: with the parameters perturbed by 20 %, P = B_I^-1 of some random
  // layouts is ill-conditioned (entries of J to 2e4), and the same jac_p in double and in long double differs by up
  // to 1.2e-11 of the largest entry (random7, measured); two double evaluations in different orders (Jets through
  // prepare + rhs, and jac_p) agree to ~1e-10. A missing or wrong chain term is of the size of an entry: 1e-9
  // still sees it. Central differences (h = 1e-6 relative) lose up to 3e-4 to the large third derivatives of
  // these models: they only guard against the Jets and the header sharing a mistake.
  const double jet_tol = 1e-9, fd_tol = 1e-3;
  check_jacobians<spec_less<cz::random3_chaplygin::model>>(jet_tol, fd_tol);
  check_jacobians<spec_less<cz::random4_chaplygin::model>>(jet_tol, fd_tol);
  check_jacobians<spec_less<cz::random5_chaplygin::model>>(jet_tol, fd_tol);
  check_jacobians<spec_less<cz::random6_chaplygin::model>>(jet_tol, fd_tol);
  check_jacobians<spec_less<cz::random7_chaplygin::model>>(jet_tol, fd_tol);
  check_jacobians<spec_less<cz::random8_chaplygin::model>>(jet_tol, fd_tol);
  check_jacobians<spec_less<cz::zeidis2019_chaplygin::model>>(jet_tol, fd_tol);
  check_jacobians<spec_less<cz::zeidis2019_pinv::model>>(jet_tol, fd_tol);
  check_jacobians<spec_less<cz::zeidis2019_pinv_nh::model>>(jet_tol, fd_tol);
  // jac_p by reverse accumulation (many parameters); the random quasi and Chaplygin headers above use it too.
  check_jacobians<spec_less<cz::random3_pinv_nh::model>>(jet_tol, fd_tol);
}

TEST_CASE("float instantiation agrees with double to float precision") {
  std::vector<float> pf(zeidis2019_ops::default_params.begin(), zeidis2019_ops::default_params.end());
  std::vector<float> cf(zeidis2019_ops::nc), ff(6);
  std::vector<double> pd(zeidis2019_ops::default_params.begin(), zeidis2019_ops::default_params.end());
  std::vector<double> cd(zeidis2019_ops::nc), fd(6);
  const float xf[6] = {0.1f, 0.2f, 0.3f, 0.5f, -0.4f, 1.1f}, uf[4] = {0.2f, -0.1f, 0.05f, 0.3f};
  const double xd[6] = {0.1f, 0.2f, 0.3f, 0.5f, -0.4f, 1.1f}, ud[4] = {0.2f, -0.1f, 0.05f, 0.3f};
  zeidis2019_ops::prepare(pf.data(), cf.data());
  zeidis2019_ops::rhs(xf, uf, cf.data(), ff.data());
  zeidis2019_ops::prepare(pd.data(), cd.data());
  zeidis2019_ops::rhs(xd, ud, cd.data(), fd.data());
  // float carries 24 bits: a few hundred operations keep ~1e-5 relative.
  for (int i = 0; i < 6; ++i) CHECK(std::abs(ff[i] - fd[i]) <= 1e-4 * (1 + std::abs(fd[i])));
}

TEST_CASE("a folded-constant header gives the same numbers as the symbolic-parameter header") {
  namespace sy = omnigen::models::zeidis2019;
  namespace fo = omnigen::models::zeidis2019_folded;
  CHECK(fo::np == 0);
  CHECK(fo::nc <= sy::nc);
  std::vector<double> cs(sy::nc), cf(fo::nc + 1);
  sy::prepare(sy::default_params.data(), cs.data());
  fo::prepare(static_cast<const double*>(nullptr), cf.data());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-2, 2);
  for (int t = 0; t < 20; ++t) {
    const double x[6] = {U(rng), U(rng), U(rng), U(rng), U(rng), U(rng)}, u[4] = {U(rng), U(rng), U(rng), U(rng)};
    double a[6], b[6];
    sy::rhs(x, u, cs.data(), a);
    fo::rhs(x, u, cf.data(), b);
    // Folding changes where rounding happens (constants folded exactly, then rounded once): 1e-13.
    for (int i = 0; i < 6; ++i) CHECK(std::abs(a[i] - b[i]) <= 1e-13 * (1 + std::abs(a[i])));
  }
}
