// sphere_newton_euler.hpp — independent first-principles model of an omniwheel vehicle on a fixed sphere, for tests.
//
// Does NOT use Borisov's reduced equation (5.2) or anything of the generator: bodies (platform and wheels) with
// their own inertia, the total angular momentum about the sphere's centre O (the vehicle turns about O, the normal
// contact forces pass through O), one spin equation per wheel about its axle, and the no-slip condition along each
// roller axis at the contact Q_i = R r_i / |r_i|, differentiated in time. The contact force is N_i e_i + Lambda_i
// alpha_i (massless free rollers transmit nothing across alpha_i in the tangent plane). Body-frame vectors
// throughout; gamma is the upward vertical in body axes, gravity -g gamma.
//
// Unknowns (omegadot, psi'', Lambda), 3 + 2n linear equations, solved by full-pivot LU. Header-only, Eigen.
#pragma once

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Dense>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace ne {

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

struct Wheel {
  V3 r, n, alpha;     // centre, axle (unit), roller axis at the contact (unit)
  double h, m, J, Jt; // radius, mass, axial and diametral inertia
};

struct Vehicle {
  double R = 1, g = 0;
  bool inside = true;
  double m0 = 0;
  V3 c0 = V3::Zero();        // platform centre of mass
  M3 Ic = M3::Zero();        // platform inertia about its own centre of mass
  std::vector<Wheel> wheels;
};

struct Result {
  V3 omegadot;
  std::vector<double> rate, rate_dot, lambda;  // psi', psi'', torque of the contact force about the axle
  std::vector<double> Lambda;                  // the unknowns: contact force along alpha_i (N, alpha_i unit)
  double kinetic = 0, potential = 0;
};

inline M3 wheel_inertia(const Wheel& w) { return w.Jt * M3::Identity() + (w.J - w.Jt) * w.n * w.n.transpose(); }
inline M3 point_inertia(double m, const V3& r) { return m * (r.squaredNorm() * M3::Identity() - r * r.transpose()); }

// external: the moment about O of any further force on the body (e.g. a friction force of the body, r_c x F).
inline Result solve(const Vehicle& v, const V3& omega, const V3& gamma, const std::vector<double>& torque,
                    const V3& external = V3::Zero()) {
  const int n = static_cast<int>(v.wheels.size());
  std::vector<V3> d(n);  // Q_i - r_i
  Result out;
  out.rate.resize(n);
  out.rate_dot.resize(n);
  out.lambda.resize(n);
  out.Lambda.resize(n);
  // Wheel rates from the no-slip condition (omega x r + (omega + psi' n) x d) . alpha = 0.
  for (int i = 0; i < n; ++i) {
    const Wheel& w = v.wheels[i];
    d[i] = (v.R / w.r.norm() - 1.0) * w.r;
    out.rate[i] = -(omega.cross(w.r + d[i])).dot(w.alpha) / (w.n.cross(d[i])).dot(w.alpha);
  }
  // Angular momentum about O: K = A omega + sum I_i n_i psi'_i.
  M3 A = v.Ic + point_inertia(v.m0, v.c0);
  V3 moment = v.m0 * v.c0;
  V3 K = V3::Zero();
  for (int i = 0; i < n; ++i) {
    const Wheel& w = v.wheels[i];
    A += point_inertia(w.m, w.r) + wheel_inertia(w);
    moment += w.m * w.r;
    K += wheel_inertia(w) * w.n * out.rate[i];
  }
  K += A * omega;

  const int N = 3 + 2 * n;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(N, N);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(N);
  // (1) K' + omega x K = sum Q_i x alpha_i Lambda_i - g moment x gamma + external
  M.block<3, 3>(0, 0) = A;
  b.head<3>() = -omega.cross(K) - v.g * moment.cross(gamma) + external;
  for (int i = 0; i < n; ++i) {
    const Wheel& w = v.wheels[i];
    const V3 Q = w.r + d[i];
    M.block<3, 1>(0, 3 + i) = wheel_inertia(w) * w.n;
    M.block<3, 1>(0, 3 + n + i) = -Q.cross(w.alpha);
    // (2) n . (H_i' + omega x H_i) = M_i + n . (d_i x alpha_i) Lambda_i,  H_i = I_i (omega + psi' n)
    const M3 Iw = wheel_inertia(w);
    const V3 H = Iw * (omega + out.rate[i] * w.n);
    M.block<1, 3>(3 + i, 0) = (Iw * w.n).transpose();
    M(3 + i, 3 + i) = w.n.dot(Iw * w.n);
    M(3 + i, 3 + n + i) = -w.n.dot(d[i].cross(w.alpha));
    b(3 + i) = torque[i] - w.n.dot(omega.cross(H));
    // (3) (omegadot x r + (omegadot + psi'' n) x d) . alpha = 0
    M.block<1, 3>(3 + n + i, 0) = (w.r + d[i]).cross(w.alpha).transpose();  // (a x r).alpha = a.(r x alpha)
    M(3 + n + i, 3 + i) = (w.n.cross(d[i])).dot(w.alpha);
  }
  const auto lu = M.fullPivLu();
  Eigen::VectorXd x = lu.solve(b);
  x += lu.solve(b - M * x);
  out.omegadot = x.head<3>();
  for (int i = 0; i < n; ++i) {
    out.rate_dot[i] = x(3 + i);
    out.Lambda[i] = x(3 + n + i);
    out.lambda[i] = v.wheels[i].n.dot(d[i].cross(v.wheels[i].alpha)) * out.Lambda[i];
  }
  // Energy: platform and wheels body by body.
  out.kinetic = 0.5 * omega.dot((v.Ic + point_inertia(v.m0, v.c0)) * omega);
  for (int i = 0; i < n; ++i) {
    const Wheel& w = v.wheels[i];
    const V3 vk = omega.cross(w.r), wi = omega + out.rate[i] * w.n;
    out.kinetic += 0.5 * w.m * vk.squaredNorm() + 0.5 * wi.dot(wheel_inertia(w) * wi);
  }
  out.potential = v.g * moment.dot(gamma);
  return out;
}

// A random vehicle: wheels at random points of the sphere of radius R -+ h, axles random tangent directions, roller
// axes at random angles in (-60, 60) deg from the drive direction (tilted, Mecanum-like), random inertias.
inline Vehicle random_vehicle(std::mt19937_64& rng, int nwheels, bool inside) {
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto unit = [&] {
    V3 e;
    do e = V3(U(-1, 1), U(-1, 1), U(-1, 1));
    while (e.norm() < 0.2 || e.norm() > 1);
    return V3(e.normalized());
  };
  Vehicle v;
  v.inside = inside;
  v.R = U(0.5, 1.0);
  v.g = 9.81;
  v.m0 = U(1, 5);
  v.c0 = 0.3 * v.R * U(0, 1) * unit();
  Eigen::Matrix3d B = Eigen::Matrix3d::Random();
  v.Ic = 0.05 * B * B.transpose() + 0.02 * M3::Identity();
  const double sigma = inside ? 1 : -1;
  for (int i = 0; i < nwheels; ++i) {
    Wheel w;
    w.h = U(0.05, 0.15);
    const V3 e = unit();
    w.r = (v.R - sigma * w.h) * e;
    w.n = (unit().cross(e)).normalized();
    const V3 up = -sigma * e, tau = w.n.cross(up);
    const double gam = U(-60, 60) * M_PI / 180;
    w.alpha = std::cos(gam) * tau + std::sin(gam) * w.n;
    w.m = U(0.1, 0.5);
    w.J = w.m * w.h * w.h * U(0.3, 0.7);
    w.Jt = w.m * w.h * w.h * U(0.2, 0.5);
    v.wheels.push_back(w);
  }
  return v;
}

// The wheels of a spec written as the sphere test specs write them (tests/data/sphere_random3.yaml): parameters
// x<i>, y<i>, z<i> (centre), ax<i>, ay<i>, az<i> (axle), gam<i> (roller angle), h, mw<i>, Ia<i>, Id<i>, read
// through p. By the spec's own definitions: axle normalised, roller axis cos(gam) drive + sin(gam) axle with
// drive = axle x up, up = -sigma r / |r|.
inline std::vector<Wheel> spec_wheels(const std::function<double(const std::string&)>& p, int nw, bool inside) {
  const double sigma = inside ? 1 : -1;
  std::vector<Wheel> wheels;
  for (int i = 0; i < nw; ++i) {
    const std::string k = std::to_string(i);
    Wheel w;
    w.r = V3(p("x" + k), p("y" + k), p("z" + k));
    w.n = V3(p("ax" + k), p("ay" + k), p("az" + k)).normalized();
    const V3 up = -sigma * w.r.normalized(), drive = w.n.cross(up);
    w.alpha = std::cos(p("gam" + k)) * drive + std::sin(p("gam" + k)) * w.n;
    w.h = p("h"), w.m = p("mw" + k), w.J = p("Ia" + k), w.Jt = p("Id" + k);
    wheels.push_back(w);
  }
  return wheels;
}

}  // namespace ne
