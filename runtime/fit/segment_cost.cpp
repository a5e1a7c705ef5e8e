// A multiple-shooting segment's residuals and exact derivatives (RK4 with its variational equations, through
// the runtime's Rk4Stepper), and the problem the segments of several logs make (segment_cost.hpp).
#include "segment_cost.hpp"

#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>
#include <vector>

#include "omnigen/integrate.hpp"

namespace omnigen::fit_detail {

namespace {

// The augmented state X and, when the Jacobian is asked for, its sensitivities S = [dX/dX0, dX/dp]: the state
// type RK4 steps (its two combinations below are found by argument-dependent lookup).
struct Sensitive {
  Eigen::VectorXd x;
  Eigen::MatrixXd S;
  bool with_S = false;
};

void rk4_stage(Sensitive& y, const Sensitive& x, double c, const Sensitive& k) {
  y.x = x.x + c * k.x;
  if (x.with_S) y.S = x.S + c * k.S;
}

void rk4_update(Sensitive& x, double c, const Sensitive& k1, const Sensitive& k2, const Sensitive& k3, const Sensitive& k4) {
  x.x += c * (k1.x + 2 * k2.x + 2 * k3.x + k4.x);
  if (x.with_S) x.S += c * (k1.S + 2 * k2.S + 2 * k3.S + k4.S);
}

}  // namespace

SegmentCost::SegmentCost(const AnyModel& m, const FitLog& log, std::vector<Measured> signals, std::vector<int> samples,
                         std::vector<int> fitted, std::vector<double> params, Eigen::MatrixXd B, double max_step)
    : m_(m), log_(log), sig_(std::move(signals)), samples_(std::move(samples)), fitted_(std::move(fitted)),
      params_(std::move(params)), B_(std::move(B)), max_step_(max_step), n_(m.nx + m.nw) {
  set_num_residuals(static_cast<int>(samples_.size() * sig_.size()));
  mutable_parameter_block_sizes()->push_back(static_cast<int>(fitted_.size()));
  mutable_parameter_block_sizes()->push_back(n_);
  for (const auto& name : m.input_names) inputs_.push_back(log.at(name).data());
}

// NX, NZ: the model's nx and nz at compile time, or Eigen::Dynamic (the sizes are then m_.nx, m_.nz).
template <int NX, int NZ>
bool SegmentCost::evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const int nf = static_cast<int>(fitted_.size()), n = n_, nx = m_.nx, nz = m_.nz, npose = nx - nz, nw = m_.nw, nu = m_.nu,
            nsig = static_cast<int>(sig_.size());
  for (int k = 0; k < nf; ++k)
    if (!std::isfinite(parameters[0][k])) return false;
  std::vector<double> p = params_;
  for (int k = 0; k < nf; ++k) p[static_cast<size_t>(fitted_[static_cast<size_t>(k)])] = parameters[0][k];
  std::vector<double> c(static_cast<size_t>(m_.nc) + 1);
  m_.prepare(p.data(), c.data());
  Sensitive X{Eigen::Map<const Eigen::VectorXd>(parameters[1], n), Eigen::MatrixXd::Zero(n, n + nf), jacobians != nullptr};
  X.S.leftCols(n).setIdentity();
  // Only the velocity rows of the augmented Jacobian are full: pose rows depend on (pose, z), angle rows on z
  // (through B), so dS = Ja S is formed from the nonzero blocks.
  Eigen::Matrix<double, NX, NX, Eigen::RowMajor> Jx(nx, nx);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Jp(nx, m_.np);
  Eigen::MatrixXd Jpf(nx, nf);
  Eigen::VectorXd u(nu);
  const std::vector<double>& T = log_.t;
  size_t hint = static_cast<size_t>(std::max(0, samples_.front() - 1));
  auto input_at = [&](double t) {  // linear interpolation; hint: the interval of the last call
    while (hint + 1 < T.size() - 1 && T[hint + 1] <= t) ++hint;
    const size_t j = hint;
    const double a = (t - T[j]) / (T[j + 1] - T[j]);
    for (int i = 0; i < nu; ++i) u(i) = (1 - a) * inputs_[static_cast<size_t>(i)][j] + a * inputs_[static_cast<size_t>(i)][j + 1];
  };
  auto deriv = [&](double t, const Sensitive& s, Sensitive& d) {
    input_at(t);
    m_.rhs(s.x.data(), u.data(), c.data(), d.x.data());
    d.x.tail(nw).noalias() = B_ * s.x.template segment<NZ>(npose, nz);
    if (!s.with_S) return;
    m_.jac_x(s.x.data(), u.data(), c.data(), Jx.data());
    m_.jac_p(s.x.data(), u.data(), p.data(), c.data(), Jp.data());
    for (int k = 0; k < nf; ++k) Jpf.col(k) = Jp.col(fitted_[static_cast<size_t>(k)]);
    d.S.template topRows<NX>(nx).noalias() = Jx * s.S.template topRows<NX>(nx);
    d.S.topRightCorner(nx, nf) += Jpf;
    d.S.bottomRows(nw).noalias() = B_ * s.S.template middleRows<NZ>(npose, nz);
  };
  Rk4Stepper<Sensitive> rk4(X);
  for (size_t s = 0; s < samples_.size(); ++s) {
    if (s > 0) {
      // RK4 from the previous sample to this one, in substeps of at most max_step.
      const double t0 = T[static_cast<size_t>(samples_[s - 1])], t1 = T[static_cast<size_t>(samples_[s])];
      const int steps = std::max(1, static_cast<int>(std::ceil((t1 - t0) / max_step_ - 1e-9)));
      const double h = (t1 - t0) / steps;
      for (int q = 0; q < steps; ++q) {
        rk4.step(deriv, t0 + q * h, X, h);
        if (!X.x.allFinite()) return false;
      }
    }
    const size_t j = static_cast<size_t>(samples_[s]);
    for (int g = 0; g < nsig; ++g) {
      const Measured& ms = sig_[static_cast<size_t>(g)];
      // The measurement is a state (pose, angle) or a wheel rate B_i z.
      const int idx = ms.kind == Measured::state ? ms.index : nx + ms.index;
      const bool rate = ms.kind == Measured::wheel_rate;
      const double h = rate ? B_.row(ms.index).dot(X.x.template segment<NZ>(npose, nz)) : X.x(idx);
      double e = h - (*ms.values)[j];
      if (ms.heading) e = std::remainder(e, 2 * M_PI);
      const bool none = ms.missing_at(j);  // no reading: the residual and its derivatives are 0
      const int row = static_cast<int>(s) * nsig + g;
      residuals[row] = none ? 0.0 : e / ms.sigma;
      if (!jacobians) continue;
      for (int k = 0; k < n + nf; ++k) {
        const double d = none ? 0.0 : (rate ? B_.row(ms.index).dot(X.S.col(k).template segment<NZ>(npose, nz)) : X.S(idx, k)) / ms.sigma;
        if (k >= n) {
          if (jacobians[0]) jacobians[0][row * nf + (k - n)] = d;
        } else if (jacobians[1]) {
          jacobians[1][row * n + k] = d;
        }
      }
    }
  }
  return true;
}

// The plane's layout (6 states of which 3 body velocities) with fixed-size Eigen types, which are faster and round
// as the fit did before it was a library (the sensitivity products' sums run in another order with dynamic
// sizes); any other layout with dynamic ones.
bool SegmentCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  if (m_.nx == 6 && m_.nz == 3) return evaluate<6, 3>(parameters, residuals, jacobians);
  return evaluate<Eigen::Dynamic, Eigen::Dynamic>(parameters, residuals, jacobians);
}

void ShootingProblem::add_log(const AnyModel& m, const FitLog& log, size_t index, const std::vector<Measured>& signals,
                              const BodyKinematics& kin, const std::vector<int>& fitted, const std::vector<double>& params,
                              const Eigen::MatrixXd& B, const OutputErrorOptions& opt, double* theta, ceres::LossFunction* loss) {
  for (LogSegment& ls : log_segments(m, log, kin, opt)) {
    Segment sg;
    sg.log = index;
    sg.x0 = std::move(ls.x0);
    sg.constant = ls.constant;
    sg.cost = new SegmentCost(m, log, signals, ls.samples, fitted, params, B, opt.max_step);
    segments.push_back(std::move(sg));
    Segment& back = segments.back();  // x0's storage stays where it is when `segments` grows
    problem.AddResidualBlock(back.cost, loss, theta, back.x0.data());
    if (!back.constant.empty())
      problem.SetManifold(back.x0.data(), new ceres::SubsetManifold(static_cast<int>(back.x0.size()), back.constant));
  }
}

std::vector<double> ShootingProblem::residuals(const Segment& s, const double* theta, double* Jt, double* Jx) const {
  std::vector<double> res(static_cast<size_t>(s.cost->num_residuals()));
  const double* blocks[2] = {theta, s.x0.data()};
  double* jacs[2] = {Jt, Jx};
  s.cost->Evaluate(blocks, res.data(), Jt || Jx ? jacs : nullptr);
  return res;
}

ceres::Solver::Options solver_options(const OutputErrorOptions& opt, int max_iterations) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.max_num_iterations = max_iterations;
  so.num_threads = opt.threads > 0 ? opt.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return so;
}

}  // namespace omnigen::fit_detail
