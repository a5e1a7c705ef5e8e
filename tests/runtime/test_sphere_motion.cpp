// The absolute motion on the sphere (runtime/omnigen/sphere_motion.hpp, issue 18): the orientation quaternion
// integrated alongside a header that does not carry it, and the wheels' contact points on the fixed sphere.
//  - closed form: a steady spin w0 about the vertical (body axis 3 up, the torques that hold it from
//    inverse_dynamics) moves every contact point along its circle of latitude at w0 rad/s; the latitudes and the
//    starting longitudes follow from the Fig. 8b geometry written out here (r_i / |r_i|);
//  - along a run with gravity and torques: |q| = 1, |contact point| = 1, R(q)^T e_z = the header's own gamma
//    (the Poisson equation integrated independently), for dopri5, ros2 and rk4; and the quaternion alongside equals
//    the one a header with `orientation: quaternion` carries in its state (tests/data/sphere_quat.yaml).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "omnigen/simulate.hpp"
#include "omnigen/sphere_motion.hpp"
#include "sphere_fig8b.hpp"
#include "sphere_quat.hpp"

using namespace omnigen;

namespace {

struct Run {
  std::vector<double> times;
  std::vector<Vec> xs;
};

Run run(const AnyModel& m, const std::vector<double>& c, const std::vector<double>& x, const std::vector<double>& u,
        double t_end, Method method, double rtol, bool alongside) {
  Run r;
  for (int k = 0; k <= 40; ++k) r.times.push_back(t_end * k / 40);
  std::vector<double> x0 = x;
  SimulateOptions opt;
  opt.method = method;
  opt.rtol = rtol;
  if (alongside) {
    const Quaternion q = orientation_from_vertical(x.data() + 3);
    x0.insert(x0.end(), q.begin(), q.end());
    opt.alongside = quaternion_alongside(m);
  }
  const InputFn input = [&](double, const double*, double* v) { std::copy(u.begin(), u.end(), v); };
  r.xs = simulate(m, c, input, Eigen::Map<const Vec>(x0.data(), static_cast<Eigen::Index>(x0.size())), r.times, opt);
  return r;
}

double wrap(double a) { return std::remainder(a, 2 * M_PI); }

}  // namespace

TEST_CASE("a steady spin about the vertical moves each contact point along its circle of latitude at the spin rate") {
  const AnyModel m = any_model(models::sphere_fig8b::table);
  REQUIRE(on_sphere(m));
  REQUIRE(quaternion_index(m) < 0);  // the header's state is (omega, gamma): the orientation goes alongside
  std::vector<double> c(static_cast<size_t>(m.nc) + 1);
  m.prepare(m.default_params.data(), c.data());
  const double w0 = 1.5;
  const std::vector<double> x = {0, 0, w0, 0, 0, 1};
  std::vector<double> tau(3);
  const double zero[3] = {0, 0, 0};
  m.inverse_dynamics(x.data(), zero, c.data(), tau.data());
  const Run r = run(m, c, x, tau, 2.0, Method::dopri5, 1e-12, true);
  // Fig. 8b: r_1,2 = (+-a, 0, sqrt((R - h)^2 - a^2)) = (+-0.06, 0, 0.08), r_3 = (0, b, sqrt((R - h)^2 - b^2)), |r_i| = 0.1.
  const double lat[3] = {std::asin(0.8), std::asin(0.8), std::asin(std::sqrt(0.0075) / 0.1)};
  const double lon0[3] = {0, M_PI, M_PI / 2};
  double worst_lat = 0, worst_lon = 0, worst_norm = 0;
  for (size_t k = 0; k < r.xs.size(); ++k) {
    const double* q = r.xs[k].data() + m.nx;
    const std::vector<double> p = contact_points(m, c, q);
    for (int i = 0; i < 3; ++i) {
      const double* pi = p.data() + 5 * i;
      worst_lat = std::max(worst_lat, std::abs(pi[4] - lat[i]));
      worst_lon = std::max(worst_lon, std::abs(wrap(pi[3] - lon0[i] - w0 * r.times[k])));
      worst_norm = std::max(worst_norm, std::abs(std::hypot(pi[0], pi[1], pi[2]) - 1));
      CHECK(std::abs(std::atan2(pi[1], pi[0]) - pi[3]) < 1e-15);
    }
  }
  INFO("latitude " << worst_lat << ", longitude " << worst_lon << ", |p| - 1 " << worst_norm);
  // rtol 1e-12 over 3 rad of turning; the spin is steady only to rounding, so errors may grow a little.
  CHECK(worst_lat < 1e-9);
  CHECK(worst_lon < 1e-9);
  CHECK(worst_norm < 1e-10);  // |q| drifts by the integration error only
}

TEST_CASE("the quaternion alongside stays a unit rotation whose vertical is the header's gamma (every method)") {
  const AnyModel m = any_model(models::sphere_fig8b::table);
  std::vector<double> p = m.default_params;
  p[static_cast<size_t>(m.param("g"))] = 9.81;
  p[static_cast<size_t>(m.param("m"))] = 2;
  p[static_cast<size_t>(m.param("r0"))] = -0.05;
  std::vector<double> c(static_cast<size_t>(m.nc) + 1);
  m.prepare(p.data(), c.data());
  const double n = std::sqrt(0.09 + 0.04 + 0.81);
  const std::vector<double> x = {0.7, -0.4, 1.1, 0.3 / n, -0.2 / n, 0.9 / n}, u = {0.02, -0.05, 0.03};
  struct Case {
    Method method;
    double rtol, tol;  // rk4: 40 fixed steps of 0.1 s at |omega| up to 5 rad/s, (h |omega|)^5 / 120 ~ 3e-4 per step
    const char* name;
  };
  for (const Case& k : {Case{Method::dopri5, 1e-12, 1e-9, "dopri5"}, Case{Method::ros2, 1e-9, 1e-6, "ros2"},
                       Case{Method::rk4, 0, 5e-3, "rk4"}}) {
    const Run r = run(m, c, x, u, 4.0, k.method, k.rtol, true);
    double worst_q = 0, worst_g = 0, worst_p = 0;
    for (const Vec& s : r.xs) {
      const double* q = s.data() + m.nx;
      worst_q = std::max(worst_q, std::abs(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) - 1));
      // gamma = R(q)^T e_z = the third row of R(q).
      const double ez_body[3] = {2 * (q[1] * q[3] - q[0] * q[2]), 2 * (q[2] * q[3] + q[0] * q[1]),
                                 q[0] * q[0] - q[1] * q[1] - q[2] * q[2] + q[3] * q[3]};
      for (int a = 0; a < 3; ++a) worst_g = std::max(worst_g, std::abs(ez_body[a] - s(3 + a)));
      const std::vector<double> pts = contact_points(m, c, q);
      for (int i = 0; i < m.nw; ++i)
        worst_p = std::max(worst_p, std::abs(std::hypot(pts[5 * i], pts[5 * i + 1], pts[5 * i + 2]) - 1));
    }
    INFO(k.name << ": |q| - 1 " << worst_q << ", |R^T e_z - gamma| " << worst_g << ", |p| - 1 " << worst_p);
    CHECK(worst_q < k.tol);
    CHECK(worst_g < k.tol);
    CHECK(worst_p < k.tol + 1e-14);
    CHECK(std::abs(r.xs.back()(0) - x[0]) > 0.05);  // it moved
  }
  // The same vehicle with the quaternion in its state (orientation: quaternion), started from the same q.
  const AnyModel mq = any_model(models::sphere_quat::table);
  REQUIRE(quaternion_index(mq) == 6);
  std::vector<double> cq(static_cast<size_t>(mq.nc) + 1);
  mq.prepare(p.data(), cq.data());  // the same parameters in the same order
  std::vector<double> xq = x;
  const Quaternion q0 = orientation_from_vertical(x.data() + 3);
  xq.insert(xq.end(), q0.begin(), q0.end());
  const Run a = run(m, c, x, u, 4.0, Method::dopri5, 1e-12, true), b = run(mq, cq, xq, u, 4.0, Method::dopri5, 1e-12, false);
  double worst = 0;
  for (size_t k = 0; k < a.xs.size(); ++k) worst = std::max(worst, (a.xs[k] - b.xs[k]).lpNorm<Eigen::Infinity>());
  INFO("alongside vs in the state: " << worst);
  CHECK(worst < 1e-9);
  // Contact points from the state's quaternion equal those from the one alongside.
  const std::vector<double> pa = contact_points(m, c, a.xs.back().data() + 6), pb = contact_points(mq, cq, b.xs.back().data() + 6);
  for (size_t i = 0; i < pa.size(); ++i) CHECK(std::abs(pa[i] - pb[i]) < 1e-9);
}

TEST_CASE("the starting orientation takes the body's vertical to e_z, also for gamma = -e_z and unnormalised gamma") {
  const double cases[][3] = {{0, 0, 1}, {0, 0, -1}, {0.3, 0.4, 0.866}, {-2, 1, 0.5}, {1, 0, 0}, {1e-9, 0, -1}};
  for (const auto& g : cases) {
    const Quaternion q = orientation_from_vertical(g);
    const double n = std::hypot(g[0], g[1], g[2]);
    CHECK(std::abs(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1) < 1e-15);
    // R(q) (g / |g|) = e_z.
    const double gu[3] = {g[0] / n, g[1] / n, g[2] / n};
    const std::array<double, 3> up = rotate(q.data(), gu);
    CHECK(std::abs(up[0]) < 1e-7);  // 1e-7: at g near -e_z the shortest arc's axis is ill-conditioned (1e-9 tilt)
    CHECK(std::abs(up[1]) < 1e-7);
    CHECK(std::abs(up[2] - 1) < 1e-14);
  }
}
