// Extended Kalman filter for a Mecanum cart, built on the header omnigen derives from cart.yaml.
//
// Simulated 20 s runs: the true cart is driven by the commanded wheel torques plus torque noise (motor ripple,
// unmodelled friction). The filter knows only the commands and reads two sensors at 100 Hz: the four wheel
// encoders (spin rates with noise) and a yaw-rate gyro. Prediction uses the generated rhs and jac_x
// (xdot = f(x, u), F = I + A dt + A^2 dt^2 / 2 with A = df/dx), the process noise maps the torque noise through
// jac_u, and the encoder model is the generated wheel_rates (linear in the body velocity, so its Jacobian is
// read off by evaluating it on unit velocities). Dead reckoning from the same encoders (least-squares body
// velocity, pose integrated) is the baseline.
//
// The torques come from a computed-torque velocity controller on the estimate (generated inverse_dynamics).
// Prints one "name value" line per figure; examples/ekf/check compares them.
#include <cart.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>

namespace cart = omnigen::models::cart;

using Vec = Eigen::Matrix<double, cart::nx, 1>;
using Mat = Eigen::Matrix<double, cart::nx, cart::nx>;
using Input = Eigen::Matrix<double, cart::nu, 1>;
using Rates = Eigen::Matrix<double, cart::nw, 1>;

struct Model {
  double c[cart::nc + 1];
  Model() { cart::prepare(cart::default_params.data(), c); }

  Vec f(const Vec& x, const Input& u) const {
    Vec xdot;
    cart::rhs(x.data(), u.data(), c, xdot.data());
    return xdot;
  }
  // One classical RK4 step with the input held.
  Vec step(const Vec& x, const Input& u, double h) const {
    const Vec k1 = f(x, u), k2 = f(x + h / 2 * k1, u), k3 = f(x + h / 2 * k2, u), k4 = f(x + h * k3, u);
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  Mat A(const Vec& x, const Input& u) const {
    Eigen::Matrix<double, cart::nx, cart::nx, Eigen::RowMajor> J;  // the header's matrices are row-major
    cart::jac_x(x.data(), u.data(), c, J.data());
    return J;
  }
  Eigen::Matrix<double, cart::nx, cart::nu> B(const Vec& x, const Input& u) const {
    Eigen::Matrix<double, cart::nx, cart::nu, Eigen::RowMajor> J;
    cart::jac_u(x.data(), u.data(), c, J.data());
    return J;
  }
  Rates rates(const Vec& x) const {
    Rates r;
    cart::wheel_rates(x.data(), c, r.data());
    return r;
  }
};

// Reference body velocity (v1, v2, omega) and its derivative: the cart drives forward, strafes and turns.
Eigen::Vector3d reference(double t, Eigen::Vector3d* rate) {
  *rate << 0.5 * 0.3 * std::cos(0.3 * t), 0.3 * 0.5 * std::cos(0.5 * t), 0.6 * 0.4 * std::cos(0.4 * t);
  return {0.3 + 0.5 * std::sin(0.3 * t), 0.3 * std::sin(0.5 * t), 0.6 * std::sin(0.4 * t)};
}

// Computed-torque velocity controller on the estimate: the generated inverse_dynamics gives the torques for
// the body acceleration zdot_ref + k (z_ref - z_est).
Input command(const Model& m, const Vec& est, double t) {
  Eigen::Vector3d rate;
  const Eigen::Vector3d z_ref = reference(t, &rate);
  const Eigen::Vector3d zdot = rate + 2.0 * (z_ref - est.tail<3>());
  Input u;
  cart::inverse_dynamics(est.data(), zdot.data(), m.c, u.data());
  return u;
}

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

struct Sums {
  double ekf_pos2 = 0, dr_pos2 = 0, ekf_phi2 = 0, dr_phi2 = 0, ekf_vel2 = 0, dr_vel2 = 0, nees = 0;
  int n = 0;
  double final_distance = 0, final_heading = 0;
};

// One simulated run with its own noise sequence; adds the squared errors to `sums`.
void run(const Model& m, unsigned seed, Sums& sums) {
  const double dt_true = 1e-3, dt = 1e-2, t_end = 20.0;
  const int substeps = static_cast<int>(std::lround(dt / dt_true));
  const double sigma_tau = 0.08;   // N m, torque noise of the true cart (held for 10 ms)
  const double sigma_enc = 0.25;   // rad/s, encoder rate noise (quantisation and roller jitter)
  const double sigma_gyro = 0.005; // rad/s, gyro noise

  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);

  // Encoder model: rates = H_z z with z = (v1, v2, omega) = x[3..5]; exact because wheel_rates is linear in z.
  Eigen::Matrix<double, cart::nw, cart::nx> H_enc = Eigen::Matrix<double, cart::nw, cart::nx>::Zero();
  for (int j = 3; j < cart::nx; ++j) {
    Vec e = Vec::Zero();
    e[j] = 1.0;
    H_enc.col(j) = m.rates(e);
  }
  Eigen::Matrix<double, cart::nw + 1, cart::nx> H;
  H.topRows<cart::nw>() = H_enc;
  H.row(cart::nw).setZero();
  H(cart::nw, 5) = 1.0;  // gyro reads omega
  Eigen::Matrix<double, cart::nw + 1, cart::nw + 1> Rm = Eigen::Matrix<double, cart::nw + 1, cart::nw + 1>::Zero();
  Rm.diagonal().head<cart::nw>().setConstant(sigma_enc * sigma_enc);
  Rm(cart::nw, cart::nw) = sigma_gyro * sigma_gyro;
  // Dead reckoning: least-squares body velocity from the encoder rates.
  const Eigen::Matrix<double, 3, cart::nw> enc_to_z =
      H_enc.rightCols<3>().completeOrthogonalDecomposition().pseudoInverse();

  Vec truth = Vec::Zero(), est = Vec::Zero();
  Mat P = Mat::Identity() * 1e-6;
  double dr_x = 0, dr_y = 0, dr_phi = 0;

  for (double t = 0; t < t_end - 1e-9; t += dt) {
    const Input u = command(m, est, t);
    // Truth: commanded torques plus noise held over the sensor period.
    Input u_true = u;
    for (int i = 0; i < cart::nu; ++i) u_true[i] += sigma_tau * normal(rng);
    for (int s = 0; s < substeps; ++s) truth = m.step(truth, u_true, dt_true);

    // Sensors at the end of the period.
    Eigen::Matrix<double, cart::nw + 1, 1> y;
    y.head<cart::nw>() = m.rates(truth);
    for (int i = 0; i < cart::nw; ++i) y[i] += sigma_enc * normal(rng);
    y[cart::nw] = truth[5] + sigma_gyro * normal(rng);

    // EKF predict: mean by RK4 on the generated rhs, covariance with the generated jac_x and jac_u.
    const Mat A = m.A(est, u);
    const Mat F = Mat::Identity() + A * dt + A * A * (dt * dt / 2);
    // Torque noise held over the period enters as (I dt + A dt^2 / 2) B w: the second term carries it into the pose.
    const Eigen::Matrix<double, cart::nx, cart::nu> G = (Mat::Identity() * dt + A * (dt * dt / 2)) * m.B(est, u);
    est = m.step(est, u, dt);
    P = F * P * F.transpose() + G * (sigma_tau * sigma_tau * Eigen::Matrix<double, cart::nu, cart::nu>::Identity()) * G.transpose();
    // EKF update with encoders and gyro.
    const Eigen::Matrix<double, cart::nw + 1, 1> innovation = y - H * est;
    const Eigen::Matrix<double, cart::nw + 1, cart::nw + 1> S = H * P * H.transpose() + Rm;
    const Eigen::Matrix<double, cart::nx, cart::nw + 1> K = P * H.transpose() * S.inverse();
    est += K * innovation;
    P = (Mat::Identity() - K * H) * P * (Mat::Identity() - K * H).transpose() + K * Rm * K.transpose();

    // Dead reckoning from the encoders alone (midpoint heading).
    const Eigen::Vector3d z = enc_to_z * y.head<cart::nw>();
    const double phi_mid = dr_phi + z[2] * dt / 2;
    dr_x += (z[0] * std::cos(phi_mid) - z[1] * std::sin(phi_mid)) * dt;
    dr_y += (z[0] * std::sin(phi_mid) + z[1] * std::cos(phi_mid)) * dt;
    dr_phi += z[2] * dt;

    Vec err = est - truth;
    err[2] = wrap(err[2]);
    sums.nees += err.dot(P.ldlt().solve(err));
    sums.ekf_pos2 += err[0] * err[0] + err[1] * err[1];
    sums.ekf_phi2 += err[2] * err[2];
    sums.ekf_vel2 += err.tail<3>().squaredNorm();
    sums.dr_pos2 += (dr_x - truth[0]) * (dr_x - truth[0]) + (dr_y - truth[1]) * (dr_y - truth[1]);
    sums.dr_phi2 += wrap(dr_phi - truth[2]) * wrap(dr_phi - truth[2]);
    sums.dr_vel2 += (z - truth.tail<3>()).squaredNorm();
    ++sums.n;
  }
  sums.final_distance = std::hypot(truth[0], truth[1]);
  sums.final_heading = truth[2];
}

int main() {
  const Model m;
  const int runs = 8;  // Monte-Carlo runs: one run's dead reckoning can end near the truth by chance
  Sums s;
  for (int k = 0; k < runs; ++k) run(m, 1000u + static_cast<unsigned>(k), s);
  std::printf("model %s (omnigen %s, %d wheels)\n", cart::model_name, cart::generator_version, cart::nw);
  std::printf("runs %d\n", runs);
  std::printf("steps %d\n", s.n);
  std::printf("final_distance_from_start_m %.6f\n", s.final_distance);
  std::printf("final_heading_rad %.6f\n", s.final_heading);
  std::printf("ekf_rms_position_m %.6f\n", std::sqrt(s.ekf_pos2 / s.n));
  std::printf("dead_reckoning_rms_position_m %.6f\n", std::sqrt(s.dr_pos2 / s.n));
  std::printf("ekf_rms_heading_rad %.6f\n", std::sqrt(s.ekf_phi2 / s.n));
  std::printf("dead_reckoning_rms_heading_rad %.6f\n", std::sqrt(s.dr_phi2 / s.n));
  std::printf("ekf_rms_velocity %.6f\n", std::sqrt(s.ekf_vel2 / s.n));
  std::printf("dead_reckoning_rms_velocity %.6f\n", std::sqrt(s.dr_vel2 / s.n));
  // Mean normalised estimation error squared: nx = 6 for a consistent filter.
  std::printf("ekf_mean_nees %.3f\n", s.nees / s.n);
  return 0;
}
