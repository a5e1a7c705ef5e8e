// Output error (omnigen/fit.hpp): the multiple-shooting fit of the free parameters, its covariance, and the
// predictions of held-out logs (segment restart and open loop).
#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "internal.hpp"
#include "omnigen/fit.hpp"
#include "segment_cost.hpp"

namespace omnigen {

using fit_detail::Measured;
using fit_detail::ShootingProblem;

namespace {

// A line per iteration on stderr (stdout carries the report), once the fit has run `after` seconds.
struct FitProgress : ceres::IterationCallback {
  explicit FitProgress(double after_) : after(after_) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (after >= 0 && s.cumulative_time_in_seconds >= after)
      std::fprintf(stderr, "fit: iteration %d: cost %.6e (change %.2e), |gradient| %.2e, |step| %.2e, %.1f s\n", s.iteration,
                   s.cost, s.cost_change, s.gradient_max_norm, s.step_norm, s.cumulative_time_in_seconds);
    return ceres::SOLVER_CONTINUE;
  }
  double after;
};

// The parameter indices of the free names.
std::vector<int> free_indices(const AnyModel& m, const std::vector<std::string>& free) {
  std::vector<int> out;
  for (const auto& f : free) {
    const int k = m.param(f);
    if (k < 0) throw std::invalid_argument("unknown parameter '" + f + "' in --free");
    out.push_back(k);
  }
  return out;
}

// A parameter that changes the wheel-rate map (geometry) cannot be fitted here: the measurement maps use B.
void refuse_geometry(const AnyModel& m, const std::vector<double>& reference, const std::vector<int>& free_idx, const Eigen::MatrixXd& B) {
  for (int k : free_idx) {
    std::vector<double> q = reference;
    q[static_cast<size_t>(k)] = q[static_cast<size_t>(k)] * 1.5 + 0.1;
    if ((wheel_rate_map(m, q) - B).norm() > 1e-12 * B.norm())
      throw std::invalid_argument("parameter '" + m.param_names[static_cast<size_t>(k)] + "' is geometry (it changes the wheel-rate map); only inertial, friction and actuator parameters can be fitted");
  }
}

// From the equation error's structure: the free parameters the output error estimates (`fitted`), and in the
// result the unidentifiable ones (held at their reference values) with the base columns they combine into.
std::vector<int> identifiable(const AnyModel& m, const EquationErrorResult& ee, const std::vector<int>& free_idx, FitResult& rep) {
  std::vector<int> fitted;
  std::vector<std::string> held;
  for (int k : free_idx) {
    bool dependent = false;
    for (int j : ee.dependent) dependent = dependent || m.theta_index[static_cast<size_t>(ee.free_theta[static_cast<size_t>(j)])] == k;
    if (dependent) held.push_back(m.param_names[static_cast<size_t>(k)]);
    else fitted.push_back(k);
  }
  for (size_t k = 0; k < ee.pivots.size(); ++k) {
    bool combined = false;
    for (size_t j = 0; j < ee.dependent.size(); ++j) combined = combined || std::abs(ee.C(static_cast<long>(k), static_cast<long>(j))) > 1e-9;
    if (combined) rep.unidentifiable.push_back(m.theta_names[static_cast<size_t>(ee.free_theta[static_cast<size_t>(ee.pivots[k])])]);
  }
  rep.unidentifiable.insert(rep.unidentifiable.end(), held.begin(), held.end());
  return fitted;
}

// Robust fit: the residual scale of each signal from the plain fit's residuals (median absolute deviation x
// 1.4826, = sigma for Gaussian residuals; spikes do not inflate it), set on every segment of its log.
void robust_scales(const ShootingProblem& sp, const std::vector<double>& theta, std::vector<std::vector<Measured>>& sigs) {
  // Each segment evaluated once; its residuals sorted into dev[log][signal] (raw units).
  std::vector<std::vector<std::vector<double>>> dev(sigs.size());
  for (size_t L = 0; L < sigs.size(); ++L) dev[L].resize(sigs[L].size());
  for (const auto& sg : sp.segments) {
    const size_t L = sg.log, ns = sigs[L].size();
    const std::vector<double> res = sp.residuals(sg, theta.data());
    for (size_t r = 0; r < res.size(); ++r)
      if (!sigs[L][r % ns].missing_at(static_cast<size_t>(sg.cost->samples()[r / ns]))) dev[L][r % ns].push_back(std::abs(res[r]) * sigs[L][r % ns].sigma);
  }
  for (size_t L = 0; L < sigs.size(); ++L)
    for (size_t g = 0; g < sigs[L].size(); ++g) {
      std::vector<double>& d = dev[L][g];
      if (d.empty()) continue;
      std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
      const double scale = std::max(1.4826 * d[d.size() / 2], 1e-3 * sigs[L][g].sigma);
      sigs[L][g].sigma = scale;
      for (const auto& sg : sp.segments)
        if (sg.log == L) sg.cost->set_sigma(g, scale);
    }
}

// Solves (and, robust, solves again with Huber's loss beyond opt.huber scales, from the plain estimate).
void solve(ShootingProblem& sp, ceres::LossFunctionWrapper& loss, std::vector<double>& theta, std::vector<std::vector<Measured>>& sigs,
           const OutputErrorOptions& opt, FitResult& rep) {
  ceres::Solver::Options so = fit_detail::solver_options(opt, opt.max_iterations);
  FitProgress progress(opt.progress ? 0.0 : opt.progress_after);
  if (progress.after >= 0) so.callbacks.push_back(&progress);
  // Relative tolerances far below the statistical uncertainty (standard errors are ~1e-3 relative and more).
  so.function_tolerance = 1e-10;
  so.parameter_tolerance = 1e-10;
  so.gradient_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &sp.problem, &summary);
  rep.iterations = static_cast<int>(summary.iterations.size());
  if (opt.huber > 0) {
    robust_scales(sp, theta, sigs);
    loss.Reset(new ceres::HuberLoss(opt.huber), ceres::TAKE_OWNERSHIP);
    ceres::Solve(so, &sp.problem, &summary);
    rep.iterations += static_cast<int>(summary.iterations.size());
  }
  rep.converged = summary.termination_type == ceres::CONVERGENCE;
  rep.message = summary.message;
}

// What one pass over the segments at the estimate gives: the Gauss-Newton information of theta with every
// segment's initial state eliminated, the weighted residual sum of squares and its lag-one products, counts.
struct Information {
  Eigen::MatrixXd H;
  double chi2 = 0, lag0 = 0, lag1 = 0;
  int residuals = 0, states = 0;
};

// One pass over the segments at the estimate: the traces, residual RMS per signal, their lag-one
// autocorrelation, and the Gauss-Newton information of theta with every segment's initial state eliminated
// (Schur complement):
//   H = sum_s [ Jt^T Jt - Jt^T Jx (Jx^T Jx)^+ Jx^T Jt ],
// Jt, Jx the segment's Jacobians in theta and in its free initial-state components. Its inverse is the
// marginal covariance of theta (what ceres::Covariance would give from the whole sparse problem, at a
// fraction of the cost: a dense SVD of all residuals took 15 s on the 60 s / 1 kHz log).
Information evaluate_at_estimate(const AnyModel& m, const std::vector<FitLog>& logs, const ShootingProblem& sp, const std::vector<double>& theta,
                                 const std::vector<std::vector<Measured>>& sigs, const OutputErrorOptions& opt, FitResult& rep) {
  const int nf = static_cast<int>(theta.size()), nx0 = m.nx + m.nw;
  std::map<std::string, std::pair<double, int>> acc;
  Information info;
  info.H = Eigen::MatrixXd::Zero(nf, nf);
  for (size_t L = 0; L < logs.size(); ++L) rep.traces.push_back(fit_detail::empty_trace(logs[L].file, sigs[L]));
  for (const auto& sg : sp.segments) {
    const int nr = sg.cost->num_residuals();
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Jt(nr, nf), Jx(nr, nx0);
    std::vector<double> res = sp.residuals(sg, theta.data(), Jt.data(), Jx.data());
    const auto& sl = sigs[sg.log];
    const size_t ns = sl.size();
    fit_detail::append_samples(rep.traces[sg.log], logs[sg.log], sl, sg.cost->samples(), res);
    // Huber: a residual beyond the threshold enters with weight sqrt(rho'(r^2)) = sqrt(huber / |r|), in the
    // information as in the residual level (what the solver minimised).
    for (size_t r = 0; r < res.size(); ++r) {
      const double wgt = opt.huber > 0 && std::abs(res[r]) > opt.huber ? std::sqrt(opt.huber / std::abs(res[r])) : 1.0;
      if (wgt < 1) ++rep.outliers;
      const Measured& ms = sl[r % ns];
      if (ms.missing_at(static_cast<size_t>(sg.cost->samples()[r / ns]))) {
        --info.residuals;  // no reading: not a residual
        continue;
      }
      auto& a = acc[ms.name];
      a.first += std::pow(res[r] * ms.sigma, 2);
      a.second += 1;
      res[r] *= wgt;
      Jt.row(static_cast<long>(r)) *= wgt;
      Jx.row(static_cast<long>(r)) *= wgt;
      info.chi2 += res[r] * res[r];
      info.lag0 += res[r] * res[r];
      if (r + ns < res.size()) info.lag1 += res[r] * res[r + ns];
    }
    info.residuals += nr;
    std::vector<int> free_x0;
    for (int q = 0; q < nx0; ++q)
      if (std::find(sg.constant.begin(), sg.constant.end(), q) == sg.constant.end()) free_x0.push_back(q);
    info.states += static_cast<int>(free_x0.size());
    Eigen::MatrixXd Jf(nr, static_cast<long>(free_x0.size()));
    for (size_t q = 0; q < free_x0.size(); ++q) Jf.col(static_cast<long>(q)) = Jx.col(free_x0[q]);
    const Eigen::MatrixXd Hss = Jf.transpose() * Jf, Hst = Jf.transpose() * Jt;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Hss);
    const Eigen::VectorXd ev = eig.eigenvalues();
    Eigen::VectorXd inv = Eigen::VectorXd::Zero(ev.size());
    for (long q = 0; q < ev.size(); ++q)
      if (ev(q) > 1e-12 * std::max(1e-300, ev.maxCoeff())) inv(q) = 1 / ev(q);
    const Eigen::MatrixXd V = eig.eigenvectors().transpose() * Hst;  // eigenbasis
    info.H += Jt.transpose() * Jt - V.transpose() * inv.asDiagonal() * V;
  }
  for (const auto& [name, a] : acc) rep.residual_rms[name] = std::sqrt(a.first / std::max(1, a.second));
  for (size_t L = 0; L < logs.size(); ++L) unwrap_heading(rep.traces[L], &logs[L]);
  return info;
}

// The covariance of theta. Residuals of a simulation are not white (input noise is integrated; quantisation is
// correlated from sample to sample): it is inflated by (1 + rho) / (1 - rho), rho the lag-one autocorrelation of
// the residuals (the effective number of independent samples of an AR(1) sequence), taken over all signals. The
// signals' sigma were noise estimates; s2 rescales to the actual residual level.
Eigen::MatrixXd covariance(const Information& info, int nf) {
  const double rho = std::clamp(info.lag0 > 0 ? info.lag1 / info.lag0 : 0.0, 0.0, 0.9999);
  const double inflation = (1 + rho) / (1 - rho);
  const double s2 = inflation * info.chi2 / std::max(1, info.residuals - nf - info.states);
  Eigen::MatrixXd Cv = Eigen::MatrixXd::Zero(nf, nf);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (info.H + info.H.transpose()));
  const Eigen::VectorXd ev = eig.eigenvalues();
  for (long q = 0; q < ev.size(); ++q)
    if (ev(q) > 1e-14 * std::max(1e-300, ev.maxCoeff()))
      Cv += eig.eigenvectors().col(q) * eig.eigenvectors().col(q).transpose() * (s2 / ev(q));
  return Cv;
}

// Estimates and standard errors per free parameter, the correlated pairs, and the base parameters (the
// equation error's structure) at the output-error estimate p.
void fill_estimates(const AnyModel& m, const std::vector<int>& free_idx, const std::vector<int>& fitted, const std::vector<double>& p,
                    const Eigen::MatrixXd& Cv, const EquationErrorResult& ee, FitResult& rep) {
  const int nf = static_cast<int>(fitted.size());
  auto std_error_of = [&](int k, double otherwise) {
    for (int q = 0; q < nf; ++q)
      if (fitted[static_cast<size_t>(q)] == k) otherwise = std::sqrt(std::max(0.0, Cv(q, q)));
    return otherwise;
  };
  for (int k : free_idx) {
    rep.estimate.push_back(p[static_cast<size_t>(k)]);
    rep.std_error.push_back(std_error_of(k, 0));
  }
  for (int a = 0; a < nf; ++a)
    for (int b = a + 1; b < nf; ++b) {
      const double d = std::sqrt(Cv(a, a) * Cv(b, b));
      if (d > 0 && std::abs(Cv(a, b) / d) > 0.95)
        rep.correlated.emplace_back(m.param_names[static_cast<size_t>(fitted[static_cast<size_t>(a)])],
                                    m.param_names[static_cast<size_t>(fitted[static_cast<size_t>(b)])]);
    }
  for (size_t k = 0; k < ee.pivots.size(); ++k) {
    BaseParameter bp = ee.base[k];
    const int pi = m.theta_index[static_cast<size_t>(ee.free_theta[static_cast<size_t>(ee.pivots[k])])];
    bp.value += p[static_cast<size_t>(pi)] - ee.params[static_cast<size_t>(pi)];
    bp.std_error = std_error_of(pi, bp.std_error);
    rep.base.push_back(bp);
  }
}

}  // namespace

FitResult fit_parameters(const AnyModel& m, const std::vector<FitLog>& logs, const std::vector<std::string>& free,
                         const std::vector<double>& reference, const OutputErrorOptions& opt) {
  if (!m.regressor || !m.jac_p || !m.jac_x)
    throw std::invalid_argument("model " + m.name + " has no inertial-parameter regressor (or jac_x, jac_p): fit takes a quasi-velocity model");
  FitResult rep;
  rep.free = free;
  const std::vector<int> free_idx = free_indices(m, free);
  const Eigen::MatrixXd B = wheel_rate_map(m, reference);
  refuse_geometry(m, reference, free_idx, B);
  // 1. Equation error: start values and the identifiable structure.
  const EquationErrorResult ee = equation_error(m, logs, free_idx, reference, opt.huber > 0);
  rep.equation_outliers = ee.rejected;
  std::vector<double> p = ee.params;
  const std::vector<int> fitted = identifiable(m, ee, free_idx, rep);
  // 2. Output error with multiple shooting.
  const int nf = static_cast<int>(fitted.size());
  std::vector<double> theta(static_cast<size_t>(nf));
  for (int k = 0; k < nf; ++k) theta[static_cast<size_t>(k)] = std::max(0.0, p[static_cast<size_t>(fitted[static_cast<size_t>(k)])]);
  std::vector<std::vector<Measured>> sigs;
  for (const auto& log : logs) sigs.push_back(fit_detail::measured_with_noise(m, log));
  if (nf == 0) throw std::invalid_argument("no free parameter the data can determine");
  // The loss is switched between the two solves of a robust fit; the problem does not own it.
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ShootingProblem sp(po);
  ceres::LossFunctionWrapper loss(nullptr, ceres::TAKE_OWNERSHIP);  // nullptr: plain least squares
  sp.problem.AddParameterBlock(theta.data(), nf);
  for (int k = 0; k < nf; ++k) sp.problem.SetParameterLowerBound(theta.data(), k, 0.0);
  for (size_t L = 0; L < logs.size(); ++L)
    sp.add_log(m, logs[L], L, sigs[L], body_kinematics(m, reference, logs[L]), fitted, p, B, opt, theta.data(), &loss);
  solve(sp, loss, theta, sigs, opt, rep);
  for (int k = 0; k < nf; ++k) p[static_cast<size_t>(fitted[static_cast<size_t>(k)])] = theta[static_cast<size_t>(k)];
  rep.params = p;
  // 3. The covariance at the estimate.
  const Information info = evaluate_at_estimate(m, logs, sp, theta, sigs, opt, rep);
  fill_estimates(m, free_idx, fitted, p, covariance(info, nf), ee, rep);
  return rep;
}

Prediction predict_log(const AnyModel& m, const FitLog& log, const std::vector<double>& params, const OutputErrorOptions& opt) {
  const std::vector<Measured> sg = fit_detail::measured_signals(m, log);
  // Nothing of the parameters is fitted: one constant dummy block (parameter 0 at its value) stands for them.
  std::vector<double> dummy = {params[0]};
  ShootingProblem sp;
  sp.problem.AddParameterBlock(dummy.data(), 1);
  sp.problem.SetParameterBlockConstant(dummy.data());
  sp.add_log(m, log, 0, sg, body_kinematics(m, params, log), {0}, params, wheel_rate_map(m, params), opt, dummy.data(), nullptr);
  ceres::Solver::Summary summary;
  ceres::Solve(fit_detail::solver_options(opt, 50), &sp.problem, &summary);
  Prediction out;
  out.trace = fit_detail::empty_trace(log.file, sg);
  std::map<std::string, std::pair<double, int>> acc;
  for (const auto& s : sp.segments) {
    const std::vector<double> res = sp.residuals(s, dummy.data());
    for (size_t r = 0; r < res.size(); ++r) {
      if (sg[r % sg.size()].missing_at(static_cast<size_t>(s.cost->samples()[r / sg.size()]))) continue;
      auto& a = acc[sg[r % sg.size()].name];
      a.first += std::pow(res[r] * sg[r % sg.size()].sigma, 2);
      a.second += 1;
    }
    fit_detail::append_samples(out.trace, log, sg, s.cost->samples(), res);
  }
  for (const auto& [n, a] : acc) out.rms[n] = std::sqrt(a.first / std::max(1, a.second));
  unwrap_heading(out.trace, &log);
  return out;
}

OpenLoop open_loop(const AnyModel& m, const FitLog& log, const std::vector<double>& params, const OutputErrorOptions& opt) {
  const std::vector<Measured> sg = fit_detail::measured_signals(m, log);  // sigma 1: residuals in signal units
  if (sg.empty()) throw std::invalid_argument("log " + log.file + " has no signal to compare with (wheel angles or rates, pose, body velocities)");
  const Eigen::MatrixXd B = wheel_rate_map(m, params);
  const BodyKinematics kin = body_kinematics(m, params, log);
  const int npose = m.nx - m.nz;  // the model's state layout: the pose, then the body velocities
  std::vector<double> x0(static_cast<size_t>(m.nx + m.nw), 0.0);
  for (int s = 0; s < npose; ++s) {
    const std::string& sn = m.state_names[static_cast<size_t>(s)];
    if (log.has(sn)) x0[static_cast<size_t>(s)] = log.at(sn)[fit_detail::first_reading(log, sn, 0, log.size() - 1)];
  }
  for (int a = 0; a < m.nz; ++a) x0[static_cast<size_t>(npose + a)] = kin.z[0][static_cast<size_t>(a)];
  for (int i = 0; i < m.nw; ++i) {
    const std::string a = "angle_" + m.wheel_names[static_cast<size_t>(i)];
    if (log.has(a)) x0[static_cast<size_t>(m.nx + i)] = log.at(a)[fit_detail::first_reading(log, a, 0, log.size() - 1)];
  }
  const double dt = (log.t.back() - log.t.front()) / static_cast<double>(log.size() - 1);
  const int stride = std::max(1, static_cast<int>(std::lround(opt.max_step / dt)));
  std::vector<int> samples;
  for (int j = 0; j < static_cast<int>(log.size()); j += stride) samples.push_back(j);
  const fit_detail::SegmentCost cost(m, log, sg, samples, {}, params, B, opt.max_step);
  std::vector<double> res(static_cast<size_t>(cost.num_residuals()));
  const double none = 0;
  const double* blocks[2] = {&none, x0.data()};
  OpenLoop out;
  out.diverged = !cost.Evaluate(blocks, res.data(), nullptr);
  if (out.diverged) std::fill(res.begin(), res.end(), std::nan(""));
  out.trace = fit_detail::empty_trace(log.file, sg);
  fit_detail::append_samples(out.trace, log, sg, samples, res);
  unwrap_heading(out.trace, &log);
  out.signals = trace_fit(out.trace, log);
  return out;
}

}  // namespace omnigen
