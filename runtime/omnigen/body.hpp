// Pose and body velocities (x, y, phi, v1, v2, omega) for models of any formalism. The quasi-velocity state is
// exactly that; the Chaplygin and pseudo-inverse states are (x, y, phi, wheel rates...), and their header's
// body_velocity maps the rates linearly to z = (v1, v2, omega): z = K r, K constant (wheel geometry only).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

#include "omnigen/any_model.hpp"

namespace omnigen {

// K (3 x rates) of a Chaplygin or pseudo-inverse model, by its columns: body_velocity of the unit rates.
inline Eigen::MatrixXd body_rate_map(const AnyModel& m, const std::vector<double>& c) {
  const int nr = m.nx - 3;
  Eigen::MatrixXd K(3, nr);
  std::vector<double> probe(static_cast<size_t>(m.nx), 0.0);
  for (int j = 0; j < nr; ++j) {
    std::fill(probe.begin(), probe.end(), 0.0);
    probe[static_cast<size_t>(3 + j)] = 1.0;
    double col[3];
    m.body_velocity(probe.data(), c.data(), col);
    K.col(j) = Eigen::Vector3d(col[0], col[1], col[2]);
  }
  return K;
}

// The rates r with K r = z, least squares with minimum norm: exact for Chaplygin (K square, invertible); for the
// pseudo-inverse model (K = B^+) the minimum-norm solution is B z, the rates that roll without slip.
inline Eigen::MatrixXd rates_of_body_velocity(const AnyModel& m, const std::vector<double>& c) {
  return body_rate_map(m, c).completeOrthogonalDecomposition().pseudoInverse();
}

// The state of model m at pose p[3] moving with body velocities z[3].
inline std::vector<double> state_from_body(const AnyModel& m, const std::vector<double>& c, const double p[3],
                                           const double z[3]) {
  std::vector<double> x(static_cast<size_t>(m.nx), 0.0);
  std::copy(p, p + 3, x.begin());
  if (m.is_quasi()) {
    std::copy(z, z + 3, x.begin() + 3);
  } else {
    const Eigen::VectorXd r = rates_of_body_velocity(m, c) * Eigen::Vector3d(z[0], z[1], z[2]);
    for (Eigen::Index j = 0; j < r.size(); ++j) x[static_cast<size_t>(3 + j)] = r(j);
  }
  return x;
}

// Body velocities z[3] of model m at state x.
inline void body_velocity_of(const AnyModel& m, const std::vector<double>& c, const double* x, double z[3]) {
  if (m.is_quasi()) std::copy(x + 3, x + 6, z);
  else m.body_velocity(x, c.data(), z);
}

}  // namespace omnigen
