// The motion of a vehicle on a sphere in absolute terms (Borisov, Kilin, Mamaev 2015, Sec. 5): the body's
// orientation as a unit quaternion q = (q0, q1, q2, q3) (q0 scalar; body to sphere-fixed frame, v_fixed = R(q)
// v_body) and, per wheel, the point of the fixed sphere it touches: the unit vector p_i = R(q) d_i, d_i = r_i / |r_i|
// the header's contact_directions, with its longitude atan2(p_y, p_x) and latitude asin(p_z) (rad). The
// sphere-fixed frame has z along the upward vertical (gamma = R(q)^T e_z).
//
// A header with `orientation: quaternion` carries q0..q3 in its state; for one without, the quaternion is
// integrated alongside the model (qdot = q (x) (0, omega) / 2, omega in body axes, x[0..2]), starting from the
// shortest rotation that takes the body's initial gamma to e_z (the fixed frame's x and y follow from that choice).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "omnigen/any_model.hpp"
#include "omnigen/simulate.hpp"

namespace omnigen {

using Quaternion = std::array<double, 4>;

inline bool on_sphere(const AnyModel& m) { return m.surface == "sphere" && m.contact_directions != nullptr; }

// Index of q0 in the state (followed by q1..q3), or -1 when the state does not carry the orientation.
inline int quaternion_index(const AnyModel& m) {
  for (int i = 0; i + 3 < m.nx; ++i)
    if (m.state_names[static_cast<size_t>(i)] == "q0" && m.state_names[static_cast<size_t>(i + 1)] == "q1" &&
        m.state_names[static_cast<size_t>(i + 2)] == "q2" && m.state_names[static_cast<size_t>(i + 3)] == "q3")
      return i;
  return -1;
}

// The shortest rotation taking the unit vector g (body axes; normalised here) to e_z: axis g x e_z, angle
// acos(g_z). Identity for g = 0 or g = e_z; a half turn about body x for g = -e_z.
inline Quaternion orientation_from_vertical(const double* gamma) {
  const double n = std::sqrt(gamma[0] * gamma[0] + gamma[1] * gamma[1] + gamma[2] * gamma[2]);
  if (!(n > 0)) return {1, 0, 0, 0};
  const double gx = gamma[0] / n, gy = gamma[1] / n, gz = gamma[2] / n;
  // q = (1 + g.e_z, g x e_z) normalised = (1 + gz, gy, -gx, 0) / |.|.
  const double w = 1 + gz, s = std::sqrt(w * w + gx * gx + gy * gy);
  if (s < 1e-12) return {0, 1, 0, 0};
  return {w / s, gy / s + 0.0, -gx / s + 0.0, 0};  // + 0.0: no -0 in the CSV
}

// R(q) v for a unit quaternion: v + 2 q0 (u x v) + 2 u x (u x v), u = (q1, q2, q3).
inline std::array<double, 3> rotate(const double* q, const double* v) {
  const double ux = q[1], uy = q[2], uz = q[3];
  const double tx = 2 * (uy * v[2] - uz * v[1]), ty = 2 * (uz * v[0] - ux * v[2]), tz = 2 * (ux * v[1] - uy * v[0]);
  return {v[0] + q[0] * tx + (uy * tz - uz * ty), v[1] + q[0] * ty + (uz * tx - ux * tz), v[2] + q[0] * tz + (ux * ty - uy * tx)};
}

// qdot = q (x) (0, omega) / 2 integrated alongside the model's state (omega = x[0..2]); its Jacobian for ros2.
inline AlongsideStates quaternion_alongside(const AnyModel& m) {
  AlongsideStates a;
  a.n = 4;
  a.rhs = [](const double* x, const double* q, double* qd) {
    const double w1 = x[0], w2 = x[1], w3 = x[2];
    qd[0] = -(q[1] * w1 + q[2] * w2 + q[3] * w3) / 2;
    qd[1] = (q[0] * w1 + q[2] * w3 - q[3] * w2) / 2;
    qd[2] = (q[0] * w2 + q[3] * w1 - q[1] * w3) / 2;
    qd[3] = (q[0] * w3 + q[1] * w2 - q[2] * w1) / 2;
  };
  const int nx = m.nx, n = m.nx + 4;
  a.jac = [nx, n](const double* x, const double* q, double* J) {
    std::fill(J, J + 4 * n, 0.0);
    auto at = [&](int row, int col) -> double& { return J[row * n + col]; };
    const double w1 = x[0], w2 = x[1], w3 = x[2];
    // d qdot / d omega.
    at(0, 0) = -q[1] / 2, at(0, 1) = -q[2] / 2, at(0, 2) = -q[3] / 2;
    at(1, 0) = q[0] / 2, at(1, 1) = -q[3] / 2, at(1, 2) = q[2] / 2;
    at(2, 0) = q[3] / 2, at(2, 1) = q[0] / 2, at(2, 2) = -q[1] / 2;
    at(3, 0) = -q[2] / 2, at(3, 1) = q[1] / 2, at(3, 2) = q[0] / 2;
    // d qdot / d q.
    const double Q[4][4] = {{0, -w1, -w2, -w3}, {w1, 0, w3, -w2}, {w2, -w3, 0, w1}, {w3, w2, -w1, 0}};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) at(i, nx + j) = Q[i][j] / 2;
  };
  return a;
}

// The CSV columns this adds for a sphere model: q0..q3 unless they are states, then per wheel the contact point
// cx_<w>, cy_<w>, cz_<w> (unit vector, sphere-fixed frame) and lon_<w>, lat_<w> (rad).
inline std::vector<std::string> sphere_columns(const AnyModel& m) {
  std::vector<std::string> cols;
  if (quaternion_index(m) < 0) cols = {"q0", "q1", "q2", "q3"};
  for (const auto& w : m.wheel_names)
    for (const char* k : {"cx_", "cy_", "cz_", "lon_", "lat_"}) cols.push_back(k + w);
  return cols;
}

// Contact points of every wheel at orientation q (unit): 5 values per wheel (cx, cy, cz, lon, lat).
inline std::vector<double> contact_points(const AnyModel& m, const std::vector<double>& c, const double* q) {
  std::vector<double> d(static_cast<size_t>(3 * m.nw)), out;
  m.contact_directions(c.data(), d.data());
  for (int i = 0; i < m.nw; ++i) {
    const std::array<double, 3> p = rotate(q, d.data() + 3 * i);
    out.insert(out.end(), {p[0], p[1], p[2], std::atan2(p[1], p[0]), std::asin(std::clamp(p[2], -1.0, 1.0))});
  }
  return out;
}

// A turn of the vehicle about a body axis e (unit) by psi(t) = psi0 s(t), s(t) = sin^2(pi t / 2) the ramp of
// Borisov's Eq. (4.6): omega = psidot e, omegadot = psiddot e (e keeps its direction in both frames), the vertical
// gamma = Rot(e, -psi) gamma0 (gammadot = gamma x omega), the orientation q = q0 (x) (cos psi/2, sin psi/2 e) with
// q0 = orientation_from_vertical(gamma0).
struct SphereSample {
  double omega[3], omegadot[3], gamma[3];
  Quaternion q;
};

inline std::function<SphereSample(double)> sphere_turn(const std::array<double, 3>& axis, double psi0,
                                                       const std::array<double, 3>& vertical) {
  const double ne = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double ng = std::sqrt(vertical[0] * vertical[0] + vertical[1] * vertical[1] + vertical[2] * vertical[2]);
  const std::array<double, 3> e = {axis[0] / ne, axis[1] / ne, axis[2] / ne}, g0 = {vertical[0] / ng, vertical[1] / ng, vertical[2] / ng};
  const Quaternion q0 = orientation_from_vertical(g0.data());
  return [=](double t) {
    const double pi = 3.14159265358979323846;
    const double s = std::sin(pi * t / 2) * std::sin(pi * t / 2), sd = pi / 2 * std::sin(pi * t), sdd = pi * pi / 2 * std::cos(pi * t);
    const double psi = psi0 * s;
    SphereSample r;
    // Rodrigues with angle -psi: g cos psi - (e x g) sin psi + e (e, g)(1 - cos psi).
    const double c = std::cos(psi), sn = std::sin(psi), eg = e[0] * g0[0] + e[1] * g0[1] + e[2] * g0[2];
    const double exg[3] = {e[1] * g0[2] - e[2] * g0[1], e[2] * g0[0] - e[0] * g0[2], e[0] * g0[1] - e[1] * g0[0]};
    for (int k = 0; k < 3; ++k) {
      r.omega[k] = psi0 * sd * e[k];
      r.omegadot[k] = psi0 * sdd * e[k];
      r.gamma[k] = g0[k] * c - exg[k] * sn + e[k] * eg * (1 - c);
    }
    // q0 (x) (w, v): w = cos psi/2, v = sin psi/2 e.
    const double w = std::cos(psi / 2), h = std::sin(psi / 2), v[3] = {h * e[0], h * e[1], h * e[2]};
    r.q = {q0[0] * w - q0[1] * v[0] - q0[2] * v[1] - q0[3] * v[2], q0[0] * v[0] + q0[1] * w + q0[2] * v[2] - q0[3] * v[1],
           q0[0] * v[1] + q0[2] * w + q0[3] * v[0] - q0[1] * v[2], q0[0] * v[2] + q0[3] * w + q0[1] * v[1] - q0[2] * v[0]};
    return r;
  };
}

}  // namespace omnigen
