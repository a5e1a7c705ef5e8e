// Control along Borisov's trajectories (Sec. 4.2, Example 1: Eq. 4.6 with psi0 = 2 pi, l0 = 1 m; Example 2: Eq. 4.7
// with R = 0.1, l0 = 1) on borisov2015_mecanum: the minimum-norm torques and the reactions against the reference
// (tests/data/reference/bkm_example{1,2}_eq4{6,7}.csv, t = 0:0.005:1), the paper's condition
// mu1 + mu2 - mu3 - mu4 = 0, and a simulation with the planned torques that follows the trajectory to 1e-8.
#include <doctest/doctest.h>


#include "borisov2015_mecanum.hpp"
#include "omnigen/integrate.hpp"
#include "omnigen/plan.hpp"

using namespace omnigen;

namespace {

// The reference CSV as rows (the runtime's reader; the header names are not needed here).
std::vector<std::vector<double>> reference_rows(const std::string& path) {
  const CsvTable table = omnigen::read_csv(path);
  std::vector<std::vector<double>> rows(table.rows(), std::vector<double>(table.names.size()));
  for (size_t k = 0; k < table.names.size(); ++k)
    for (size_t r = 0; r < table.rows(); ++r) rows[r][k] = table.columns[k][r];
  return rows;
}

void check_example(const PoseTrajectory& traj, const std::string& csv) {
  const AnyModel m = omnigen::any_model(omnigen::models::borisov2015_mecanum::table);
  std::vector<double> c(static_cast<size_t>(m.nc) + 1);
  m.prepare(m.default_params.data(), c.data());
  const auto rows = plan(m, c, traj, 1.0, 0.005);
  const auto ref = reference_rows(OMNIGEN_REFERENCE_DIR "/" + csv);
  REQUIRE(rows.size() == ref.size());
  double peak = 0;
  for (const auto& r : ref)
    for (int i = 14; i < 18; ++i) peak = std::max(peak, std::abs(r[static_cast<size_t>(i)]));
  for (size_t k = 0; k < rows.size(); ++k) {
    INFO("t = ", rows[k].t);
    // Columns: 0 t, 1-3 pose, 14-17 M1..M4, 18-21 lambda1..4. The reference wheels have axle +e1 (docs/findings.md
    // section 1, realisation A); ours, drive_angle 90deg, have axle -e1, so each spin angle, torque and
    // reaction changes sign.
    for (int i = 0; i < 3; ++i) CHECK(std::abs(rows[k].pose.p[i] - ref[k][static_cast<size_t>(1 + i)]) <= 1e-12);
    for (int i = 0; i < 4; ++i) {
      // 1e-9 of the peak torque: both are exact formulas in double; the reference solves (2.3) with pinv.
      CHECK(std::abs(-rows[k].tau[static_cast<size_t>(i)] - ref[k][static_cast<size_t>(14 + i)]) <= 1e-9 * peak);
      CHECK(std::abs(-rows[k].lambda[static_cast<size_t>(i)] - ref[k][static_cast<size_t>(18 + i)]) <= 1e-9 * peak);
    }
    // Minimum norm: mu1 + mu2 - mu3 - mu4 = 0 (equal s_i h_i, so the same for the torques).
    const auto& t = rows[k].tau;
    CHECK(std::abs(t[0] + t[1] - t[2] - t[3]) <= 1e-12 * peak);
  }
  // Simulate with the planned torques (evaluated at each instant) from the trajectory's initial state.
  const Rhs f = [&](double t, const Vec& x, Vec& xdot) {
    double xs[6], zdot[3], u[4];
    body_motion(traj(t), xs, zdot);
    m.inverse_dynamics(xs, zdot, c.data(), u);
    xdot.resize(6);
    m.rhs(x.data(), u, c.data(), xdot.data());
  };
  double x0[6], z0[3];
  body_motion(traj(0), x0, z0);
  Dopri5Options opt;
  opt.rtol = 1e-12;
  opt.atol = Vec::Constant(6, 1e-12);
  const auto xs = dopri5(f, 0, Eigen::Map<Vec>(x0, 6), {0.5, 1.0}, opt);
  double want[6], zd[3];
  body_motion(traj(1.0), want, zd);
  for (int i = 0; i < 6; ++i) CHECK(std::abs(xs[1](i) - want[i]) <= 1e-8);
}

}  // namespace

TEST_CASE("Borisov Example 1 (Eq. 4.6): minimum-norm torques and reactions") { check_example(line_rotate(1.0, 2 * 3.14159265358979323846), "bkm_example1_eq46.csv"); }
TEST_CASE("Borisov Example 2 (Eq. 4.7): minimum-norm torques and reactions") { check_example(sine(0.1, 1.0), "bkm_example2_eq47.csv"); }

TEST_CASE("weighted torques: equal weights give the generated minimum norm; others satisfy the optimality conditions") {
  const AnyModel m = omnigen::any_model(omnigen::models::borisov2015_mecanum::table);
  std::vector<double> c(static_cast<size_t>(m.nc) + 1);
  m.prepare(m.default_params.data(), c.data());
  const PoseTrajectory traj = sine(0.1, 1.0);
  const std::vector<double> w = {1, 4, 0.5, 2};
  const auto plain = plan(m, c, traj, 1.0, 0.1), ones = plan(m, c, traj, 1.0, 0.1, {1, 1, 1, 1}),
             weighted = plan(m, c, traj, 1.0, 0.1, w);
  for (size_t k = 0; k < plain.size(); ++k) {
    double x[6], zdot[3];
    body_motion(plain[k].pose, x, zdot);
    double peak = 0;
    for (double v : plain[k].tau) peak = std::max(peak, std::abs(v));
    for (size_t i = 0; i < 4; ++i) CHECK(std::abs(ones[k].tau[i] - plain[k].tau[i]) < 1e-12 * std::max(1.0, peak));
    // Feasible: the model driven by the weighted torques has the trajectory's accelerations.
    std::vector<double> f(6);
    m.rhs(x, weighted[k].tau.data(), c.data(), f.data());
    for (int i = 0; i < 3; ++i) CHECK(f[static_cast<size_t>(3 + i)] == doctest::Approx(zdot[i]).epsilon(1e-10));
    // Optimal (the KKT condition of the convex problem): W tau is orthogonal to every torque change that leaves the
    // motion unchanged, the kernel of the torque-to-acceleration map K read off the model (rhs is affine in tau).
    Eigen::MatrixXd K(3, 4);
    std::vector<double> u(4, 0.0), f0(6);
    m.rhs(x, u.data(), c.data(), f0.data());
    for (int j = 0; j < 4; ++j) {
      std::fill(u.begin(), u.end(), 0.0);
      u[static_cast<size_t>(j)] = 1;
      m.rhs(x, u.data(), c.data(), f.data());
      for (int i = 0; i < 3; ++i) K(i, j) = f[static_cast<size_t>(3 + i)] - f0[static_cast<size_t>(3 + i)];
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    const Eigen::MatrixXd N = lu.kernel();
    REQUIRE(N.cols() == 1);
    double g = 0, scale = 0;
    for (int i = 0; i < 4; ++i) {
      const double term = N(i, 0) * w[static_cast<size_t>(i)] * weighted[k].tau[static_cast<size_t>(i)];
      g += term;
      scale += std::abs(term);
    }
    CHECK(std::abs(g) <= 1e-12 * std::max(scale, 1e-300) + 1e-15);
    // And it differs from the unweighted choice (the weights matter).
    double diff = 0;
    for (size_t i = 0; i < 4; ++i) diff = std::max(diff, std::abs(weighted[k].tau[i] - plain[k].tau[i]));
    CHECK(diff > 1e-6 * peak);
  }
}

// Plans for the other formalisms: Chaplygin's form is the same mechanics, so its minimum-norm torques are the
// quasi-velocity ones; the pseudo-inverse model is other dynamics, and its torques must make it follow the path.
#include "zeidis2019.hpp"
#include "zeidis2019_chaplygin.hpp"
#include "zeidis2019_pinv.hpp"

TEST_CASE("planning for Chaplygin and pseudo-inverse models: torques that make each model follow Eq. 4.7") {
  const AnyModel quasi = omnigen::any_model(omnigen::models::zeidis2019::table);
  const AnyModel chap = omnigen::any_model(omnigen::models::zeidis2019_chaplygin::table, "zeidis2019");
  const AnyModel pinv = omnigen::any_model(omnigen::models::zeidis2019_pinv::table, "zeidis2019");
  auto prepared = [](const AnyModel& m) {
    std::vector<double> c(static_cast<size_t>(m.nc) + 1);
    m.prepare(m.default_params.data(), c.data());
    return c;
  };
  const auto cq = prepared(quasi), cc = prepared(chap), cp = prepared(pinv);
  const PoseTrajectory traj = sine(0.1, 1.0);
  const auto pq = plan(quasi, cq, traj, 1.0, 0.05), pc = plan(chap, cc, traj, 1.0, 0.05), pp = plan(pinv, cp, traj, 1.0, 0.05);
  double peak = 0, diff_chap = 0, diff_pinv = 0;
  for (size_t k = 0; k < pq.size(); ++k)
    for (size_t i = 0; i < 4; ++i) {
      peak = std::max(peak, std::abs(pq[k].tau[i]));
      diff_chap = std::max(diff_chap, std::abs(pq[k].tau[i] - pc[k].tau[i]));
      diff_pinv = std::max(diff_pinv, std::abs(pq[k].tau[i] - pp[k].tau[i]));
    }
  MESSAGE("peak torque " << peak << " N m; Chaplygin - quasi " << diff_chap << ", pseudo-inverse - quasi " << diff_pinv);
  CHECK(diff_chap < 1e-10 * peak);
  CHECK(diff_pinv > 1e-3 * peak);  // a different model needs different torques
  // Chaplygin's reactions are the quasi-velocity model's (one mechanics, Borisov Eq. 2.2 along the same motion).
  REQUIRE(pc[0].lambda.size() == pq[0].lambda.size());
  double diff_lambda = 0;
  for (size_t k = 0; k < pq.size(); ++k)
    for (size_t i = 0; i < pq[k].lambda.size(); ++i) diff_lambda = std::max(diff_lambda, std::abs(pq[k].lambda[i] - pc[k].lambda[i]));
  CHECK(diff_lambda < 1e-10 * peak);
  // Each model driven by its own planned torques (recomputed at every time) follows the trajectory.
  for (const auto* mc : {&chap, &pinv}) {
    const AnyModel& m = *mc;
    const auto& c = &m == &chap ? cc : cp;
    const Rhs f = [&](double t, const Vec& x, Vec& xdot) {
      double q[6], zdot[3];
      body_motion(traj(t), q, zdot);
      const std::vector<double> xr = state_from_body(m, c, q, q + 3);
      std::vector<double> u(4);
      inverse_dynamics_of(m, c, xr.data(), zdot, {}, u.data());
      xdot.resize(m.nx);
      m.rhs(x.data(), u.data(), c.data(), xdot.data());
    };
    double q0[6], zd0[3];
    body_motion(traj(0), q0, zd0);
    const std::vector<double> x0 = state_from_body(m, c, q0, q0 + 3);
    Dopri5Options opt;
    opt.rtol = 1e-12;
    opt.atol = Vec::Constant(m.nx, 1e-12);
    const auto xs = dopri5(f, 0, Eigen::Map<const Vec>(x0.data(), m.nx), {0.5, 1.0}, opt);
    for (size_t j = 0; j < 2; ++j) {
      const PoseSample r = traj(0.5 * static_cast<double>(j + 1));
      for (int i = 0; i < 3; ++i) CHECK(std::abs(xs[j](i) - r.p[i]) < 1e-8);
    }
  }
}
