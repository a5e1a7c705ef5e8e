// Closed-loop tracking of a pose trajectory: computed torque plus PD on the pose error. The commanded world
// acceleration a = a_ref + kd (v_ref - v) + kp (p_ref - p) (x, y and phi alike) becomes body accelerations with
// the current heading and velocities, and the generated inverse dynamics turns those into torques. On the exact
// model the pose error then obeys e'' + kd e' + kp e = 0.
#pragma once

#include <cmath>
#include <vector>

#include "omnigen/plan.hpp"
#include "omnigen/simulate.hpp"

namespace omnigen {

struct TrackingGains {
  double kp = 25, kd = 10;      // critically damped at 5 rad/s
  std::vector<double> weights;  // torque weights (inverse_dynamics_of); empty = minimum norm
};

// Torques u[nu] at time t and state x of model m (any formalism).
inline void tracking_torques(const AnyModel& m, const std::vector<double>& c, const PoseTrajectory& traj,
                             const TrackingGains& k, double t, const double* x, double* u) {
  const PoseSample ref = traj(t);
  double z[3];
  body_velocity_of(m, c, x, z);
  const double ph = x[2], cs = std::cos(ph), sn = std::sin(ph);
  // World velocity of the state.
  const double v[3] = {cs * z[0] - sn * z[1], sn * z[0] + cs * z[1], z[2]};
  PoseSample cmd{{x[0], x[1], x[2]}, {v[0], v[1], v[2]}, {}};
  for (int i = 0; i < 3; ++i) cmd.a[i] = ref.a[i] + k.kd * (ref.v[i] - v[i]) + k.kp * (ref.p[i] - x[i]);
  double state[6], zdot[3];
  body_motion(cmd, state, zdot);
  inverse_dynamics_of(m, c, x, zdot, k.weights, u);
}

// Simulates the closed loop from x0; returns the states at `times`.
inline std::vector<Vec> track(const AnyModel& m, const std::vector<double>& c, const PoseTrajectory& traj,
                              const TrackingGains& k, const Vec& x0, const std::vector<double>& times,
                              const SimulateOptions& opt = {}) {
  const InputFn controller = [&](double t, const double* x, double* u) { tracking_torques(m, c, traj, k, t, x, u); };
  return simulate(m, c, controller, x0, times, opt);
}

}  // namespace omnigen
