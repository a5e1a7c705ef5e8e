// Identification of inertia, friction and motor parameters from logged runs (issue 6).
//
// 1. equation_error(): body velocities and accelerations from the logged wheel angles / rates or pose (local
//    cubic fits, smoothing_half_width), the generated regressor stacked over the samples, and linear least
//    squares for the free parameters the equations are linear in. Columns that are combinations of earlier
//    columns (in theta order) are found numerically on the data; those parameters are not separately
//    identifiable: they stay at their reference values and the combination (a base parameter) is reported.
// 2. output_error(): the model simulated from candidate parameters and compared with the logged signals
//    (Ceres, Levenberg-Marquardt). Multiple shooting: the log is cut into segments, each with its own initial
//    state among the unknowns, so a poor start does not diverge over the whole run. Gradients are exact
//    derivatives of the RK4 discretisation: the variational equations integrated with the generated jac_x and
//    jac_p (no numeric differentiation). Lower bounds keep every free parameter >= 0. Starts from (1).
//    Standard errors from the Gauss-Newton information of the parameters with the segments' initial states
//    eliminated, residuals weighted by the per-signal RMS.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "omnigen/any_model.hpp"
#include "omnigen/fit_signals.hpp"

namespace omnigen {

struct BaseParameter {
  std::string formula;
  double value = 0, std_error = 0;
};

// Logged and predicted signals of one log at the samples the output error compares (for --plot). Segments
// restart from their own fitted initial state, so the prediction may jump where one segment ends.
struct FitTrace {
  std::string file;
  std::vector<std::string> signals;
  std::vector<double> t;
  std::vector<int> rows;                               // the log row of each sample
  std::vector<std::vector<double>> logged, predicted;  // [signal][sample]
};

// The heading of a trace made continuous (a logged yaw often wraps at +-pi or 2 pi; the residual is taken
// modulo 2 pi): logged unwrapped, predicted = logged + the residual. Samples `log` marks missing do not take
// part (each valid sample is unwrapped against the last valid one).
inline void unwrap_heading(FitTrace& tr, const FitLog* log = nullptr) {
  for (size_t g = 0; g < tr.signals.size(); ++g) {
    if (tr.signals[g] != "phi") continue;
    auto& lg = tr.logged[g];
    auto& pr = tr.predicted[g];
    long last = -1;
    for (size_t j = 0; j < lg.size(); ++j) {
      if (log && j < tr.rows.size() && log->is_missing("phi", static_cast<size_t>(tr.rows[j]))) continue;
      const double e = std::remainder(pr[j] - lg[j], 2 * M_PI);
      if (last >= 0) lg[j] = lg[static_cast<size_t>(last)] + std::remainder(lg[j] - lg[static_cast<size_t>(last)], 2 * M_PI);
      pr[j] = lg[j] + e;
      last = static_cast<long>(j);
    }
  }
}

// How well a predicted signal follows the logged one, over the samples that have a reading: RMS of the error,
// the NRMSE fit 100 (1 - |y - yhat| / |y - mean y|) of system-identification tools (100: perfect; 0: no better
// than the mean; negative: worse) and R^2 = 1 - |y - yhat|^2 / |y - mean y|^2.
struct SignalFit {
  double rms = 0, nrmse_fit = 0, r2 = 0;
  int samples = 0;
};

inline std::map<std::string, SignalFit> trace_fit(const FitTrace& tr, const FitLog& log) {
  std::map<std::string, SignalFit> out;
  for (size_t g = 0; g < tr.signals.size(); ++g) {
    double sum = 0, see = 0, syy = 0;
    int n = 0;
    auto valid = [&](size_t j) { return j >= tr.rows.size() || !log.is_missing(tr.signals[g], static_cast<size_t>(tr.rows[j])); };
    for (size_t j = 0; j < tr.t.size(); ++j)
      if (valid(j)) sum += tr.logged[g][j], ++n;
    const double mean = sum / std::max(1, n);
    for (size_t j = 0; j < tr.t.size(); ++j)
      if (valid(j)) see += std::pow(tr.logged[g][j] - tr.predicted[g][j], 2), syy += std::pow(tr.logged[g][j] - mean, 2);
    SignalFit f;
    f.samples = n;
    f.rms = std::sqrt(see / std::max(1, n));
    f.nrmse_fit = syy > 0 ? 100 * (1 - std::sqrt(see / syy)) : std::nan("");
    f.r2 = syy > 0 ? 1 - see / syy : std::nan("");
    out[tr.signals[g]] = f;
  }
  return out;
}

struct FitReport {
  std::vector<std::string> free;          // as requested
  std::vector<double> estimate, std_error;  // per free parameter (std_error 0 for one held at its reference)
  std::vector<BaseParameter> base;
  std::vector<std::string> unidentifiable;
  std::vector<std::pair<std::string, std::string>> correlated;  // |correlation| > 0.95
  std::map<std::string, double> residual_rms;                   // by signal
  std::vector<double> params;                                   // full parameter vector at the estimate
  bool converged = false;
  std::string message;
  int iterations = 0;
  int outliers = 0;               // robust fit: output-error residuals beyond the Huber threshold (down-weighted)
  int equation_outliers = 0;      // robust fit: equation-error rows dropped (beyond 4 robust sigmas)
  std::vector<FitTrace> traces;   // per log
};

// ------------------------------------------------------------------------------------------------------------
// Body velocities z = (v1, v2, omega) and their derivatives from the log.

struct BodyKinematics {
  std::vector<std::array<double, 3>> z, zdot;
  std::string source;  // "wheel angles", "wheel rates", "pose"
  int half = 3;        // smoothing half-width (samples): the first and last `half` samples have biased derivatives
  int despiked = 0;    // samples replaced as spikes
};

// Wheel-rate map B (nw x 3) at parameters p: rates = B z.
inline Eigen::MatrixXd wheel_rate_map(const AnyModel& m, const std::vector<double>& p) {
  std::vector<double> c(static_cast<size_t>(m.nc) + 1), x(static_cast<size_t>(m.nx), 0.0), r(static_cast<size_t>(m.nw));
  m.prepare(p.data(), c.data());
  Eigen::MatrixXd B(m.nw, 3);
  for (int a = 0; a < 3; ++a) {
    std::fill(x.begin(), x.end(), 0.0);
    x[static_cast<size_t>(3 + a)] = 1;
    m.wheel_rates(x.data(), c.data(), r.data());
    for (int i = 0; i < m.nw; ++i) B(i, a) = r[static_cast<size_t>(i)];
  }
  return B;
}

inline bool has_all(const FitLog& log, const std::string& prefix, const std::vector<std::string>& wheels) {
  for (const auto& w : wheels)
    if (!log.has(prefix + w)) return false;
  return true;
}

// Samples within `half` rows of a missing one (their smoothing window reaches it); all 0 without a mask.
inline std::vector<char> near_missing(const std::vector<char>* missing, size_t n, int half) {
  std::vector<char> near(n, 0);
  if (!missing) return near;
  for (size_t j = 0; j < n; ++j)
    if ((*missing)[j])
      for (size_t q = j >= static_cast<size_t>(half) ? j - static_cast<size_t>(half) : 0; q < std::min(n, j + static_cast<size_t>(half) + 1); ++q) near[q] = 1;
  return near;
}

// The first sample at or after `from` with a reading of `name` (or `from` if there is none).
inline size_t first_reading(const FitLog& log, const std::string& name, size_t from, size_t to) {
  for (size_t j = from; j <= to && j < log.size(); ++j)
    if (!log.is_missing(name, j)) return j;
  return from;
}

// `remove_spikes`: the logged signals are despiked (fit_signals.hpp) before they are differentiated.
inline BodyKinematics body_kinematics(const AnyModel& m, const std::vector<double>& p, const FitLog& log, bool remove_spikes = false) {
  const size_t n = log.size();
  BodyKinematics k;
  k.z.assign(n, {0, 0, 0});
  k.zdot.assign(n, {0, 0, 0});
  const bool angles = has_all(log, "angle_", m.wheel_names), rates = has_all(log, "rate_", m.wheel_names);
  if (angles || rates) {
    k.source = angles ? "wheel angles" : "wheel rates";
    const Eigen::MatrixXd B = wheel_rate_map(m, p);
    const Eigen::MatrixXd Bp = (B.transpose() * B).ldlt().solve(B.transpose());  // z = B^+ rates
    std::vector<std::vector<double>> clean;
    std::vector<const std::vector<double>*> signals;
    for (const auto& w : m.wheel_names) signals.push_back(&log.at((angles ? "angle_" : "rate_") + w));
    if (remove_spikes) {
      const int h0 = choose_half_width(log.t, signals);
      for (auto& sp : signals) {
        clean.push_back(*sp);
        k.despiked += despike(log.t, clean.back(), h0);
      }
      for (size_t i = 0; i < signals.size(); ++i) signals[i] = &clean[i];
    }
    const int half = k.half = choose_half_width(log.t, signals);
    for (int i = 0; i < m.nw; ++i) {
      const Smoothed s = smooth_derivatives(log.t, *signals[static_cast<size_t>(i)], half);
      const std::vector<double>& rate = angles ? s.d1 : s.value;
      const std::vector<double>& acc = angles ? s.d2 : s.d1;
      for (size_t j = 0; j < n; ++j)
        for (int a = 0; a < 3; ++a) {
          k.z[j][static_cast<size_t>(a)] += Bp(a, i) * rate[j];
          k.zdot[j][static_cast<size_t>(a)] += Bp(a, i) * acc[j];
        }
    }
    return k;
  }
  if (log.has("x") && log.has("y") && log.has("phi")) {
    // v = R(phi)^T pdot, omega = phidot; vdot = R^T pddot - omega J v.
    k.source = "pose";
    std::vector<double> phi = log.at("phi");
    for (size_t j = 1; j < n; ++j) phi[j] = phi[j - 1] + std::remainder(phi[j] - phi[j - 1], 2 * M_PI);  // unwrap
    const int half = k.half = choose_half_width(log.t, {&log.at("x"), &log.at("y"), &phi});
    const Smoothed X = smooth_derivatives(log.t, log.at("x"), half), Yy = smooth_derivatives(log.t, log.at("y"), half),
                   P = smooth_derivatives(log.t, phi, half);
    for (size_t j = 0; j < n; ++j) {
      const double c = std::cos(P.value[j]), s = std::sin(P.value[j]);
      const double v1 = c * X.d1[j] + s * Yy.d1[j], v2 = -s * X.d1[j] + c * Yy.d1[j], om = P.d1[j];
      k.z[j] = {v1, v2, om};
      k.zdot[j] = {c * X.d2[j] + s * Yy.d2[j] + om * v2, -s * X.d2[j] + c * Yy.d2[j] - om * v1, P.d2[j]};
    }
    return k;
  }
  throw std::invalid_argument("log " + log.file + " has neither all wheel angles (angle_<wheel>), all wheel rates (rate_<wheel>) nor the pose (x, y, phi)");
}

// ------------------------------------------------------------------------------------------------------------
// Equation error.

struct EquationErrorResult {
  std::vector<int> free_theta;      // theta columns that are free, in theta order
  std::vector<int> pivots;          // positions in free_theta that are base columns
  std::vector<int> dependent;       // positions in free_theta held at their reference value
  Eigen::MatrixXd C;                // column dependent[j] = sum_k C(k, j) column pivots[k]
  std::vector<BaseParameter> base;  // one per pivot
  std::vector<double> params;       // reference parameters with the pivots estimated
  std::array<double, 3> rms{};      // residual RMS of the three equations
  int rows = 0;
  int rejected = 0;                 // rows dropped as outliers
  int despiked = 0;                 // logged samples replaced as spikes before differentiation
};

inline std::string format_number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// `free`: parameter indices (into p) to estimate; those not in theta are left at `reference`.
// `reject_outliers`: rows whose first-pass residual exceeds 4 robust sigmas of their equation are dropped in
// the second pass (a glitch in a logged signal spoils its smoothing window; the rest of the log stays).
inline EquationErrorResult equation_error(const AnyModel& m, const std::vector<FitLog>& logs, const std::vector<int>& free,
                                          const std::vector<double>& reference, bool reject_outliers = false) {
  EquationErrorResult r;
  r.params = reference;
  for (int j = 0; j < m.ntheta; ++j)
    if (std::find(free.begin(), free.end(), m.theta_index[static_cast<size_t>(j)]) != free.end()) r.free_theta.push_back(j);
  const int nf = static_cast<int>(r.free_theta.size());
  if (nf == 0) return r;
  // Stack A theta_free = b over the interior samples (the window's edge samples have biased derivatives), in
  // one matrix [A | b] with a row per equation and sample.
  // Samples whose smoothing window reaches a missing reading of a signal the kinematics come from are left out.
  std::vector<BodyKinematics> kin;
  std::vector<std::vector<char>> skip;
  int rows = 0;
  for (const auto& log : logs) {
    kin.push_back(body_kinematics(m, reference, log, reject_outliers));
    r.despiked += kin.back().despiked;
    const BodyKinematics& k = kin.back();
    std::vector<std::string> source;
    if (k.source == "pose") source = {"x", "y", "phi"};
    else
      for (const auto& w : m.wheel_names) source.push_back((k.source == "wheel angles" ? "angle_" : "rate_") + w);
    skip.emplace_back(log.size(), 0);
    for (const auto& name : source)
      if (log.missing.count(name)) {
        const std::vector<char> near = near_missing(&log.missing.at(name), log.size(), k.half);
        for (size_t j = 0; j < log.size(); ++j) skip.back()[j] |= near[j];
      }
    for (int j = k.half; j + k.half < static_cast<int>(log.size()); ++j) rows += skip.back()[static_cast<size_t>(j)] ? 0 : 3;
  }
  if (rows < 3 * nf) throw std::invalid_argument("too few samples for the equation-error fit");
  Eigen::MatrixXd Ab(rows, nf + 1);
  std::vector<double> Y(static_cast<size_t>(3 * m.ntheta) + 1), bu(3), x(static_cast<size_t>(m.nx), 0.0), u(static_cast<size_t>(m.nu));
  int row = 0;
  for (size_t L = 0; L < logs.size(); ++L) {
    const BodyKinematics& k = kin[L];
    std::vector<const double*> inputs;
    for (const auto& name : m.input_names) inputs.push_back(logs[L].at(name).data());
    for (int j = k.half; j + k.half < static_cast<int>(logs[L].size()); ++j) {
      const size_t js = static_cast<size_t>(j);
      if (skip[L][js]) continue;
      for (int a = 0; a < 3; ++a) x[static_cast<size_t>(3 + a)] = k.z[js][static_cast<size_t>(a)];
      for (int i = 0; i < m.nu; ++i) u[static_cast<size_t>(i)] = inputs[static_cast<size_t>(i)][js];
      m.regressor(x.data(), k.zdot[js].data(), u.data(), reference.data(), Y.data(), bu.data());
      for (int a = 0; a < 3; ++a) {
        double rhs = bu[static_cast<size_t>(a)];
        for (int t = 0, q = 0; t < m.ntheta; ++t) {
          const double y = Y[static_cast<size_t>(a * m.ntheta + t)];
          if (q < nf && r.free_theta[static_cast<size_t>(q)] == t) Ab(row + a, q++) = y;
          else rhs -= y * reference[static_cast<size_t>(m.theta_index[static_cast<size_t>(t)])];
        }
        Ab(row + a, nf) = rhs;
      }
      row += 3;
    }
  }
  r.rows = rows;
  // The three equations (force x, force y, torque: different units) are weighted by their residual RMS, in two
  // passes (the first weights by the RMS of b). Each pass: one Householder QR of the weighted [A | b] without
  // pivoting, so the columns stay in theta order and |R(j, j)| is the distance of column j from the span of the
  // earlier ones (Gram-Schmidt in theta order); everything after that works on the small R: Aw = Q R.
  Eigen::Vector3d w;
  for (int a = 0; a < 3; ++a) {
    double ss = 0;
    for (int i = a; i < rows; i += 3) ss += Ab(i, nf) * Ab(i, nf);
    w(a) = 1 / std::max(1e-300, std::sqrt(ss / (rows / 3)));
  }
  auto reference_of = [&](int j) { return reference[static_cast<size_t>(m.theta_index[static_cast<size_t>(r.free_theta[static_cast<size_t>(j)])])]; };
  Eigen::MatrixXd Aw(rows, nf + 1);
  Eigen::VectorXd beta;
  Eigen::MatrixXd Rp;  // R restricted to the pivot columns
  double s2 = 0;
  std::vector<char> dropped(static_cast<size_t>(rows), 0);
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::VectorXd wr(rows);
    for (int i = 0; i < rows; ++i) wr(i) = dropped[static_cast<size_t>(i)] ? 0.0 : w(i % 3);
    Aw = wr.asDiagonal() * Ab;
    const Eigen::VectorXd norms = Aw.colwise().norm();
    Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(Aw);  // in place: Aw now holds the factorisation
    const Eigen::MatrixXd R = qr.matrixQR().topRows(nf + 1).triangularView<Eigen::Upper>();
    // Base columns: in theta order, a column within 1e-7 (relative) of the span of the earlier ones is dependent.
    r.pivots.clear();
    r.dependent.clear();
    for (int j = 0; j < nf; ++j) (norms(j) > 0 && std::abs(R(j, j)) > 1e-7 * norms(j) ? r.pivots : r.dependent).push_back(j);
    const long np = static_cast<long>(r.pivots.size());
    Rp = Eigen::MatrixXd(nf + 1, np);
    for (long k = 0; k < np; ++k) Rp.col(k) = R.col(r.pivots[static_cast<size_t>(k)]);
    Eigen::VectorXd rhs = R.col(nf);  // Q^T bw, minus the dependent columns at their reference values
    for (int j : r.dependent) rhs -= R.col(j) * reference_of(j);
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> small(Rp);
    beta = small.solve(rhs);
    r.C = Eigen::MatrixXd(np, static_cast<long>(r.dependent.size()));
    for (size_t j = 0; j < r.dependent.size(); ++j) r.C.col(static_cast<long>(j)) = small.solve(R.col(r.dependent[j]));
    // Residual per equation (unweighted), for the report and the next pass's weights.
    Eigen::VectorXd coef = Eigen::VectorXd::Zero(nf + 1);
    coef(nf) = -1;
    for (long k = 0; k < np; ++k) coef(r.pivots[static_cast<size_t>(k)]) = beta(k);
    for (int j : r.dependent) coef(j) = reference_of(j);
    const Eigen::VectorXd e = Ab * coef;
    Eigen::Vector3d ss = Eigen::Vector3d::Zero(), kept = Eigen::Vector3d::Zero();
    for (int i = 0; i < rows; ++i)
      if (!dropped[static_cast<size_t>(i)]) ss(i % 3) += e(i) * e(i), kept(i % 3) += 1;
    const double sw = ss.dot(w.cwiseAbs2());
    for (int a = 0; a < 3; ++a) {
      r.rms[static_cast<size_t>(a)] = std::sqrt(ss(a) / std::max(1.0, kept(a)));
      if (pass == 0) w(a) = 1 / std::max(1e-300, r.rms[static_cast<size_t>(a)]);
    }
    s2 = sw / std::max(1.0, kept.sum() - static_cast<double>(np));
    if (pass == 0 && reject_outliers) {
      // Beyond 4 robust sigmas (median absolute deviation x 1.4826 per equation: spikes do not inflate it).
      std::array<double, 3> scale{};
      for (int a = 0; a < 3; ++a) {
        std::vector<double> dev;
        for (int i = a; i < rows; i += 3) dev.push_back(std::abs(e(i)));
        std::nth_element(dev.begin(), dev.begin() + static_cast<long>(dev.size() / 2), dev.end());
        scale[static_cast<size_t>(a)] = 1.4826 * dev[dev.size() / 2];
      }
      for (int i = 0; i < rows; ++i)
        if (std::abs(e(i)) > 4 * scale[static_cast<size_t>(i % 3)]) dropped[static_cast<size_t>(i)] = 1, ++r.rejected;
    }
  }
  // Standard errors: sigma^2 (Ap^T Ap)^-1 = sigma^2 (Rp^T Rp)^-1 on the weighted problem.
  const Eigen::MatrixXd cov = s2 * (Rp.transpose() * Rp).inverse();
  for (size_t k = 0; k < r.pivots.size(); ++k) {
    const int tp = r.free_theta[static_cast<size_t>(r.pivots[k])];
    const int pi = m.theta_index[static_cast<size_t>(tp)];
    BaseParameter bp;
    bp.formula = m.theta_names[static_cast<size_t>(tp)];
    bp.value = beta(static_cast<long>(k));
    double held = 0;
    for (size_t j = 0; j < r.dependent.size(); ++j) {
      const double c = r.C(static_cast<long>(k), static_cast<long>(j));
      if (std::abs(c) < 1e-9) continue;
      const int td = r.free_theta[static_cast<size_t>(r.dependent[j])];
      // Unweighted coefficient: the weights scale rows, not columns, so C is already in parameter units.
      bp.formula += (c < 0 ? " - " : " + ") + format_number(std::abs(c)) + "*" + m.theta_names[static_cast<size_t>(td)];
      held += c * reference[static_cast<size_t>(m.theta_index[static_cast<size_t>(td)])];
    }
    bp.value += held;
    bp.std_error = std::sqrt(cov(static_cast<long>(k), static_cast<long>(k)));
    r.base.push_back(bp);
    r.params[static_cast<size_t>(pi)] = beta(static_cast<long>(k));
  }
  return r;
}

// ------------------------------------------------------------------------------------------------------------
// Output error.

struct OutputErrorOptions {
  double segment_seconds = 2.0;   // multiple-shooting segment length
  double max_step = 0.001;        // s: RK4 step bound (the Coulomb tanh is stiff near zero rate); a fast log is subsampled to it
  int max_iterations = 100;
  int threads = 0;                // segments evaluated in parallel; 0 = one per hardware thread
  bool progress = false;          // a line per Ceres iteration on stderr
  double progress_after = -1;     // s: ... or only once the fit has run this long (-1: never unless `progress`)
  // Outlier rejection: residuals (in units of their signal's noise) beyond `huber` count linearly (Huber loss)
  // instead of quadratically (the scale re-estimated robustly from a first, plain fit's residuals), and
  // equation-error rows beyond 4 robust sigmas are dropped. 0 = plain least squares.
  double huber = 0;
};

// The measured signals of a log the simulation is compared with.
struct Measured {
  std::string name;
  int kind;  // 0 state x[index], 1 wheel angle (augmented state 6 + index), 2 wheel rate index
  int index;
  const std::vector<double>* values;
  double sigma = 1;
  const std::vector<char>* missing = nullptr;  // samples without a reading (FitLog::missing), or none
  bool missing_at(size_t j) const { return missing && (*missing)[j] != 0; }
};

inline std::vector<Measured> measured_signals(const AnyModel& m, const FitLog& log) {
  std::vector<Measured> out;
  for (int i = 0; i < m.nw; ++i)
    if (log.has("angle_" + m.wheel_names[static_cast<size_t>(i)]))
      out.push_back({"angle_" + m.wheel_names[static_cast<size_t>(i)], 1, i, &log.at("angle_" + m.wheel_names[static_cast<size_t>(i)])});
  for (int i = 0; i < m.nw; ++i)
    if (log.has("rate_" + m.wheel_names[static_cast<size_t>(i)]) && !log.has("angle_" + m.wheel_names[static_cast<size_t>(i)]))
      out.push_back({"rate_" + m.wheel_names[static_cast<size_t>(i)], 2, i, &log.at("rate_" + m.wheel_names[static_cast<size_t>(i)])});
  for (int s = 0; s < 6; ++s)
    if (log.has(m.state_names[static_cast<size_t>(s)]))
      out.push_back({m.state_names[static_cast<size_t>(s)], 0, s, &log.at(m.state_names[static_cast<size_t>(s)])});
  for (auto& ms : out)
    if (log.missing.count(ms.name)) ms.missing = &log.missing.at(ms.name);
  return out;
}

// One multiple-shooting segment: samples [first, last] of one log (every `stride`-th), unknowns = the free
// parameters and the segment's initial augmented state X0 = (x, y, phi, v1, v2, omega, angle_1..angle_nw).
class SegmentCost : public ceres::CostFunction {
 public:
  SegmentCost(const AnyModel& m, const FitLog& log, std::vector<Measured> signals, std::vector<int> samples,
              std::vector<int> fitted, std::vector<double> params, Eigen::MatrixXd B)
      : m_(m), log_(log), sig_(std::move(signals)), samples_(std::move(samples)), fitted_(std::move(fitted)),
        params_(std::move(params)), B_(std::move(B)), n_(6 + m.nw) {
    set_num_residuals(static_cast<int>(samples_.size() * sig_.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(fitted_.size()));
    mutable_parameter_block_sizes()->push_back(n_);
    for (const auto& name : m.input_names) inputs_.push_back(log.at(name).data());
  }

  // Thread-safe (Ceres evaluates segments in parallel): all work space is local to the call, sized once.
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int nf = static_cast<int>(fitted_.size()), n = n_, nw = m_.nw, nu = m_.nu, nsig = static_cast<int>(sig_.size());
    for (int k = 0; k < nf; ++k)
      if (!std::isfinite(parameters[0][k])) return false;
    std::vector<double> p = params_;
    for (int k = 0; k < nf; ++k) p[static_cast<size_t>(fitted_[static_cast<size_t>(k)])] = parameters[0][k];
    std::vector<double> c(static_cast<size_t>(m_.nc) + 1);
    m_.prepare(p.data(), c.data());
    const bool jac = jacobians != nullptr;
    Eigen::VectorXd X = Eigen::Map<const Eigen::VectorXd>(parameters[1], n), Xt(n), k1(n), k2(n), k3(n), k4(n);
    // Sensitivities S = [dX/dX0, dX/dp]. Only the velocity rows of the augmented Jacobian are full: pose rows
    // depend on (phi, z), angle rows on z (through B), so dS = Ja S is formed from the nonzero blocks.
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(n, n + nf), St(n, n + nf), K1(n, n + nf), K2(n, n + nf), K3(n, n + nf), K4(n, n + nf);
    S.leftCols(n).setIdentity();
    Eigen::Matrix<double, 6, 6, Eigen::RowMajor> Jx;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Jp(6, m_.np);
    Eigen::MatrixXd Jpf(6, nf);
    Eigen::VectorXd u0(nu), um(nu), u1(nu);
    double f[6];
    auto deriv = [&](const Eigen::VectorXd& Xs, const Eigen::VectorXd& u, Eigen::VectorXd& F, Eigen::MatrixXd* dS, const Eigen::MatrixXd& Ss) {
      m_.rhs(Xs.data(), u.data(), c.data(), f);
      for (int i = 0; i < 6; ++i) F(i) = f[i];
      F.tail(nw).noalias() = B_ * Xs.segment<3>(3);
      if (!dS) return;
      m_.jac_x(Xs.data(), u.data(), c.data(), Jx.data());
      m_.jac_p(Xs.data(), u.data(), p.data(), c.data(), Jp.data());
      for (int k = 0; k < nf; ++k) Jpf.col(k) = Jp.col(fitted_[static_cast<size_t>(k)]);
      dS->topRows<6>().noalias() = Jx * Ss.topRows<6>();
      dS->topRightCorner(6, nf) += Jpf;
      dS->bottomRows(nw).noalias() = B_ * Ss.middleRows<3>(3);
    };
    const std::vector<double>& T = log_.t;
    auto input_at = [&](double t, size_t& j, Eigen::VectorXd& u) {  // linear interpolation; j: interval hint
      while (j + 1 < T.size() - 1 && T[j + 1] <= t) ++j;
      const double a = (t - T[j]) / (T[j + 1] - T[j]);
      for (int i = 0; i < nu; ++i) u(i) = (1 - a) * inputs_[static_cast<size_t>(i)][j] + a * inputs_[static_cast<size_t>(i)][j + 1];
    };
    size_t hint = static_cast<size_t>(std::max(0, samples_.front() - 1));
    for (size_t s = 0; s < samples_.size(); ++s) {
      if (s > 0) {
        // RK4 from the previous sample to this one, in substeps of at most max_step.
        const double t0 = T[static_cast<size_t>(samples_[s - 1])], t1 = T[static_cast<size_t>(samples_[s])];
        const int steps = std::max(1, static_cast<int>(std::ceil((t1 - t0) / max_step_ - 1e-9)));
        const double h = (t1 - t0) / steps;
        for (int q = 0; q < steps; ++q) {
          const double ta = t0 + q * h;
          input_at(ta, hint, u0);
          input_at(ta + h / 2, hint, um);
          input_at(ta + h, hint, u1);
          deriv(X, u0, k1, jac ? &K1 : nullptr, S);
          Xt = X + h / 2 * k1;
          if (jac) St = S + h / 2 * K1;
          deriv(Xt, um, k2, jac ? &K2 : nullptr, St);
          Xt = X + h / 2 * k2;
          if (jac) St = S + h / 2 * K2;
          deriv(Xt, um, k3, jac ? &K3 : nullptr, St);
          Xt = X + h * k3;
          if (jac) St = S + h * K3;
          deriv(Xt, u1, k4, jac ? &K4 : nullptr, St);
          X += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
          if (jac) S += h / 6 * (K1 + 2 * K2 + 2 * K3 + K4);
          if (!X.allFinite()) return false;
        }
      }
      const size_t j = static_cast<size_t>(samples_[s]);
      for (int g = 0; g < nsig; ++g) {
        const Measured& ms = sig_[static_cast<size_t>(g)];
        // The measurement is a state (pose, angle) or a wheel rate B_i z.
        const int idx = ms.kind == 0 ? ms.index : 6 + ms.index;
        const double h = ms.kind == 2 ? B_.row(ms.index).dot(X.segment<3>(3)) : X(idx);
        double e = h - (*ms.values)[j];
        if (ms.kind == 0 && ms.index == 2) e = std::remainder(e, 2 * M_PI);  // heading
        const bool none = ms.missing_at(j);  // no reading: the residual and its derivatives are 0
        const int row = static_cast<int>(s) * nsig + g;
        residuals[row] = none ? 0.0 : e / ms.sigma;
        if (!jac) continue;
        for (int k = 0; k < n + nf; ++k) {
          const double d = none ? 0.0 : (ms.kind == 2 ? B_.row(ms.index).dot(S.col(k).segment<3>(3)) : S(idx, k)) / ms.sigma;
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

  double max_step_ = 0.004;
  const std::vector<int>& samples() const { return samples_; }
  void set_sigma(size_t signal, double sigma) { sig_[signal].sigma = sigma; }

 private:
  const AnyModel& m_;
  const FitLog& log_;
  std::vector<Measured> sig_;
  std::vector<int> samples_, fitted_;
  std::vector<double> params_;
  Eigen::MatrixXd B_;
  int n_;
  std::vector<const double*> inputs_;
};

// A line per iteration on stderr (stdout carries the report), once the fit has run `after` seconds.
// The multiple-shooting segments of one log, the same for fitting and for prediction: every
// opt.segment_seconds a segment of every stride-th sample (stride: the RK4 step bound opt.max_step), the last one
// dropped when it has fewer than two steps. Its initial augmented state (pose, body velocities, wheel angles; the
// layout of the model's states, npose = nx - nz pose coordinates) starts from the log: the pose and angles where
// logged, else held fixed (x, y do not act on the dynamics; unmeasured coordinates are unobservable), the body
// velocities from the log's kinematics.
struct LogSegment {
  std::vector<int> samples;   // sample indices
  std::vector<double> x0;     // initial augmented state (nx + nw)
  std::vector<int> constant;  // components of x0 held fixed
};

inline std::vector<LogSegment> log_segments(const AnyModel& m, const FitLog& log, const BodyKinematics& kin,
                                            const OutputErrorOptions& opt) {
  const int n = static_cast<int>(log.size()), npose = m.nx - m.nz;
  const double dt = (log.t.back() - log.t.front()) / static_cast<double>(n - 1);
  const int stride = std::max(1, static_cast<int>(std::lround(opt.max_step / dt)));
  const int per_seg = std::max(2, static_cast<int>(std::lround(opt.segment_seconds / dt)));
  std::vector<LogSegment> out;
  for (int first = 0; first + 2 * stride < n; first += per_seg) {
    const int last = std::min(n - 1, first + per_seg);
    LogSegment sg;
    for (int j = first; j <= last; j += stride) sg.samples.push_back(j);
    sg.x0.assign(static_cast<size_t>(m.nx + m.nw), 0.0);
    for (int a = 0; a < m.nz; ++a) sg.x0[static_cast<size_t>(npose + a)] = kin.z[static_cast<size_t>(first)][static_cast<size_t>(a)];
    for (int s = 0; s < npose; ++s) {
      const std::string& name = m.state_names[static_cast<size_t>(s)];
      // The segment's first sample with a reading (a missing reading is no start value).
      if (log.has(name)) sg.x0[static_cast<size_t>(s)] = log.at(name)[first_reading(log, name, static_cast<size_t>(first), static_cast<size_t>(last))];
      else sg.constant.push_back(s);
    }
    for (int i = 0; i < m.nw; ++i) {
      const std::string a = "angle_" + m.wheel_names[static_cast<size_t>(i)];
      if (log.has(a)) sg.x0[static_cast<size_t>(m.nx + i)] = log.at(a)[static_cast<size_t>(first)];
      else sg.constant.push_back(m.nx + i);
    }
    out.push_back(std::move(sg));
  }
  return out;
}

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

// The free parameters' estimates with standard errors, from the logs; `reference` = values of everything not
// estimated (and the starting point of the equation-error fit).
inline FitReport fit_parameters(const AnyModel& m, const std::vector<FitLog>& logs, const std::vector<std::string>& free,
                                const std::vector<double>& reference, const OutputErrorOptions& opt = {}) {
  FitReport rep;
  rep.free = free;
  std::vector<int> free_idx;
  for (const auto& f : free) {
    const int k = m.param(f);
    if (k < 0) throw std::invalid_argument("unknown parameter '" + f + "' in --free");
    free_idx.push_back(k);
  }
  // A parameter that changes the wheel-rate map (geometry) cannot be fitted here: the measurement maps use B.
  const Eigen::MatrixXd B = wheel_rate_map(m, reference);
  for (int k : free_idx) {
    std::vector<double> q = reference;
    q[static_cast<size_t>(k)] = q[static_cast<size_t>(k)] * 1.5 + 0.1;
    if ((wheel_rate_map(m, q) - B).norm() > 1e-12 * B.norm())
      throw std::invalid_argument("parameter '" + m.param_names[static_cast<size_t>(k)] + "' is geometry (it changes the wheel-rate map); only inertial, friction and actuator parameters can be fitted");
  }
  // 1. Equation error: start values and the identifiable structure.
  const EquationErrorResult ee = equation_error(m, logs, free_idx, reference, opt.huber > 0);
  rep.equation_outliers = ee.rejected;
  std::vector<double> p = ee.params;
  std::vector<int> fitted;  // free parameters Ceres estimates (dependent theta columns held)
  std::vector<std::string> held;
  for (int k : free_idx) {
    bool dependent = false;
    for (int j : ee.dependent) dependent = dependent || m.theta_index[static_cast<size_t>(ee.free_theta[static_cast<size_t>(j)])] == k;
    if (dependent) held.push_back(m.param_names[static_cast<size_t>(k)]);
    else fitted.push_back(k);
  }
  // Unidentifiable: the held parameters and the base columns they are combined with.
  for (size_t k = 0; k < ee.pivots.size(); ++k) {
    bool combined = false;
    for (size_t j = 0; j < ee.dependent.size(); ++j) combined = combined || std::abs(ee.C(static_cast<long>(k), static_cast<long>(j))) > 1e-9;
    if (combined) rep.unidentifiable.push_back(m.theta_names[static_cast<size_t>(ee.free_theta[static_cast<size_t>(ee.pivots[k])])]);
  }
  rep.unidentifiable.insert(rep.unidentifiable.end(), held.begin(), held.end());

  // 2. Output error with multiple shooting.
  const int nf = static_cast<int>(fitted.size());
  std::vector<double> theta(static_cast<size_t>(nf));
  for (int k = 0; k < nf; ++k) theta[static_cast<size_t>(k)] = std::max(0.0, p[static_cast<size_t>(fitted[static_cast<size_t>(k)])]);
  struct Seg {
    std::vector<double> x0;
    SegmentCost* cost;
    const FitLog* log;
    std::vector<int> constant;  // components of x0 held (unmeasured pose and angles)
  };
  std::vector<Seg> segs;
  std::vector<std::vector<Measured>> sigs;
  for (const auto& log : logs) {
    std::vector<Measured> sg = measured_signals(m, log);
    if (sg.empty()) throw std::invalid_argument("log " + log.file + " has no signal to compare with (wheel angles or rates, pose, body velocities)");
    // Per-signal scale: the deviation from a local cubic fit (noise), floored at 1e-9 of the signal's range.
    for (auto& s : sg) {
      const Smoothed sm = smooth_derivatives(log.t, *s.values, choose_half_width(log.t, {s.values}));
      // Missing samples, and the smoothing windows that reach them, do not count.
      const std::vector<char> near = near_missing(s.missing, log.size(), smoothing_half_width(log.t));
      double ss = 0, lo = 1e300, hi = -1e300;
      int used = 0;
      for (size_t j = 0; j < log.size(); ++j) {
        if (near[j]) continue;
        ss += std::pow((*s.values)[j] - sm.value[j], 2), ++used;
        lo = std::min(lo, (*s.values)[j]), hi = std::max(hi, (*s.values)[j]);
      }
      if (used == 0) throw std::invalid_argument("log " + log.file + ": signal '" + s.name + "' has no reading (every sample is marked missing)");
      s.sigma = std::max(std::sqrt(ss / static_cast<double>(used)), 1e-9 * std::max(1e-9, hi - lo));
    }
    sigs.push_back(sg);
  }
  // The loss is switched between the two solves of a robust fit; the problem does not own it.
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  ceres::LossFunctionWrapper loss(nullptr, ceres::TAKE_OWNERSHIP);  // nullptr: plain least squares
  if (nf == 0) throw std::invalid_argument("no free parameter the data can determine");
  problem.AddParameterBlock(theta.data(), nf);
  for (int k = 0; k < nf; ++k) problem.SetParameterLowerBound(theta.data(), k, 0.0);
  segs.reserve(1000);
  for (size_t L = 0; L < logs.size(); ++L) {
    const FitLog& log = logs[L];
    for (LogSegment& ls : log_segments(m, log, body_kinematics(m, reference, log), opt)) {
      Seg sg;
      sg.log = &log;
      sg.x0 = std::move(ls.x0);
      sg.constant = ls.constant;
      sg.cost = new SegmentCost(m, log, sigs[L], ls.samples, fitted, p, B);
      sg.cost->max_step_ = opt.max_step;
      segs.push_back(sg);
      Seg& back = segs.back();
      problem.AddResidualBlock(back.cost, &loss, theta.data(), back.x0.data());
      if (!ls.constant.empty())
        problem.SetManifold(back.x0.data(), new ceres::SubsetManifold(static_cast<int>(back.x0.size()), ls.constant));
    }
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.max_num_iterations = opt.max_iterations;
  FitProgress progress(opt.progress ? 0.0 : opt.progress_after);
  if (progress.after >= 0) so.callbacks.push_back(&progress);
  // Relative tolerances far below the statistical uncertainty (standard errors are ~1e-3 relative and more).
  so.function_tolerance = 1e-10;
  so.parameter_tolerance = 1e-10;
  so.gradient_tolerance = 1e-14;
  so.num_threads = opt.threads > 0 ? opt.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  rep.iterations = static_cast<int>(summary.iterations.size());
  if (opt.huber > 0) {
    // Robust fit: the residual scale of each signal from the plain fit's residuals (median absolute deviation x
    // 1.4826, = sigma for Gaussian residuals; spikes do not inflate it), then Huber's loss beyond `huber` such
    // scales, from the plain estimate.
    // Each segment evaluated once; its residuals sorted into dev[log][signal] (raw units).
    std::vector<std::vector<std::vector<double>>> dev(logs.size());
    for (size_t L = 0; L < logs.size(); ++L) dev[L].resize(sigs[L].size());
    for (auto& sg : segs) {
      const size_t L = static_cast<size_t>(sg.log - logs.data()), ns = sigs[L].size();
      std::vector<double> res(static_cast<size_t>(sg.cost->num_residuals()));
      const double* blocks[2] = {theta.data(), sg.x0.data()};
      sg.cost->Evaluate(blocks, res.data(), nullptr);
      for (size_t r = 0; r < res.size(); ++r)
        if (!sigs[L][r % ns].missing_at(static_cast<size_t>(sg.cost->samples()[r / ns]))) dev[L][r % ns].push_back(std::abs(res[r]) * sigs[L][r % ns].sigma);
    }
    for (size_t L = 0; L < logs.size(); ++L)
      for (size_t g = 0; g < sigs[L].size(); ++g) {
        std::vector<double>& d = dev[L][g];
        if (d.empty()) continue;
        std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
        const double scale = std::max(1.4826 * d[d.size() / 2], 1e-3 * sigs[L][g].sigma);
        sigs[L][g].sigma = scale;
        for (auto& sg : segs)
          if (sg.log == &logs[L]) sg.cost->set_sigma(g, scale);
      }
    loss.Reset(new ceres::HuberLoss(opt.huber), ceres::TAKE_OWNERSHIP);
    ceres::Solve(so, &problem, &summary);
    rep.iterations += static_cast<int>(summary.iterations.size());
  }
  rep.converged = summary.termination_type == ceres::CONVERGENCE;
  rep.message = summary.message;
  for (int k = 0; k < nf; ++k) p[static_cast<size_t>(fitted[static_cast<size_t>(k)])] = theta[static_cast<size_t>(k)];
  rep.params = p;

  // One pass over the segments at the estimate: residual RMS per signal, their lag-one autocorrelation, and the
  // Gauss-Newton information of theta with every segment's initial state eliminated (Schur complement):
  //   H = sum_s [ Jt^T Jt - Jt^T Jx (Jx^T Jx)^+ Jx^T Jt ],
  // Jt, Jx the segment's Jacobians in theta and in its free initial-state components. Its inverse is the
  // marginal covariance of theta (what ceres::Covariance would give from the whole sparse problem, at a
  // fraction of the cost: a dense SVD of all residuals took 15 s on the 60 s / 1 kHz log).
  std::map<std::string, std::pair<double, int>> acc;
  double chi2 = 0, lag0 = 0, lag1 = 0;
  int nres = 0, nstate = 0;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nf, nf);
  rep.traces.resize(logs.size());
  for (size_t L = 0; L < logs.size(); ++L) {
    rep.traces[L].file = logs[L].file;
    for (const auto& ms : sigs[L]) rep.traces[L].signals.push_back(ms.name);
    rep.traces[L].logged.resize(sigs[L].size());
    rep.traces[L].predicted.resize(sigs[L].size());
  }
  for (auto& sg : segs) {
    const int nr = sg.cost->num_residuals(), nx0 = 6 + m.nw;
    std::vector<double> res(static_cast<size_t>(nr));
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Jt(nr, nf), Jx(nr, nx0);
    const double* blocks[2] = {theta.data(), sg.x0.data()};
    double* jacs[2] = {Jt.data(), Jx.data()};
    sg.cost->Evaluate(blocks, res.data(), jacs);
    const size_t L = static_cast<size_t>(sg.log - logs.data());
    const auto& sl = sigs[L];
    const size_t ns = sl.size();
    FitTrace& tr = rep.traces[L];
    for (size_t q = 0; q < sg.cost->samples().size(); ++q) {
      const int j = sg.cost->samples()[q];
      tr.t.push_back(sg.log->t[static_cast<size_t>(j)]);
      tr.rows.push_back(j);
      for (size_t g = 0; g < ns; ++g) {
        const double logged = (*sl[g].values)[static_cast<size_t>(j)];
        tr.logged[g].push_back(logged);
        tr.predicted[g].push_back(logged + res[q * ns + g] * sl[g].sigma);
      }
    }
    // Huber: a residual beyond the threshold enters with weight sqrt(rho'(r^2)) = sqrt(huber / |r|), in the
    // information as in the residual level (what the solver minimised).
    for (size_t r = 0; r < res.size(); ++r) {
      const double wgt = opt.huber > 0 && std::abs(res[r]) > opt.huber ? std::sqrt(opt.huber / std::abs(res[r])) : 1.0;
      if (wgt < 1) ++rep.outliers;
      const Measured& ms = sl[r % ns];
      if (ms.missing_at(static_cast<size_t>(sg.cost->samples()[r / ns]))) {
        --nres;  // no reading: not a residual
        continue;
      }
      auto& a = acc[ms.name];
      a.first += std::pow(res[r] * ms.sigma, 2);
      a.second += 1;
      res[r] *= wgt;
      Jt.row(static_cast<long>(r)) *= wgt;
      Jx.row(static_cast<long>(r)) *= wgt;
      chi2 += res[r] * res[r];
      lag0 += res[r] * res[r];
      if (r + ns < res.size()) lag1 += res[r] * res[r + ns];
    }
    nres += nr;
    std::vector<int> free_x0;
    for (int q = 0; q < nx0; ++q)
      if (std::find(sg.constant.begin(), sg.constant.end(), q) == sg.constant.end()) free_x0.push_back(q);
    nstate += static_cast<int>(free_x0.size());
    Eigen::MatrixXd Jf(nr, static_cast<long>(free_x0.size()));
    for (size_t q = 0; q < free_x0.size(); ++q) Jf.col(static_cast<long>(q)) = Jx.col(free_x0[q]);
    const Eigen::MatrixXd Hss = Jf.transpose() * Jf, Hst = Jf.transpose() * Jt;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Hss);
    const Eigen::VectorXd ev = eig.eigenvalues();
    Eigen::VectorXd inv = Eigen::VectorXd::Zero(ev.size());
    for (long q = 0; q < ev.size(); ++q)
      if (ev(q) > 1e-12 * std::max(1e-300, ev.maxCoeff())) inv(q) = 1 / ev(q);
    const Eigen::MatrixXd V = eig.eigenvectors().transpose() * Hst;  // eigenbasis
    H += Jt.transpose() * Jt - V.transpose() * inv.asDiagonal() * V;
  }
  for (const auto& [name, a] : acc) rep.residual_rms[name] = std::sqrt(a.first / std::max(1, a.second));
  for (size_t L = 0; L < logs.size(); ++L) unwrap_heading(rep.traces[L], &logs[L]);
  // Residuals of a simulation are not white (input noise is integrated; quantisation is correlated from sample
  // to sample): the covariance is inflated by (1 + rho) / (1 - rho), rho the lag-one autocorrelation of the
  // residuals (the effective number of independent samples of an AR(1) sequence), taken over all signals.
  const double rho = std::clamp(lag0 > 0 ? lag1 / lag0 : 0.0, 0.0, 0.9999);
  const double inflation = (1 + rho) / (1 - rho);
  // The signals' sigma were noise estimates; s2 rescales to the actual residual level.
  const double s2 = inflation * chi2 / std::max(1, nres - nf - nstate);
  Eigen::MatrixXd Cv = Eigen::MatrixXd::Zero(nf, nf);
  {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (H + H.transpose()));
    const Eigen::VectorXd ev = eig.eigenvalues();
    for (long q = 0; q < ev.size(); ++q)
      if (ev(q) > 1e-14 * std::max(1e-300, ev.maxCoeff()))
        Cv += eig.eigenvectors().col(q) * eig.eigenvectors().col(q).transpose() * (s2 / ev(q));
  }
  for (int k : free_idx) {
    rep.estimate.push_back(p[static_cast<size_t>(k)]);
    double se = 0;
    for (int q = 0; q < nf; ++q)
      if (fitted[static_cast<size_t>(q)] == k) se = std::sqrt(std::max(0.0, Cv(q, q)));
    rep.std_error.push_back(se);
  }
  for (int a = 0; a < nf; ++a)
    for (int b = a + 1; b < nf; ++b) {
      const double d = std::sqrt(Cv(a, a) * Cv(b, b));
      if (d > 0 && std::abs(Cv(a, b) / d) > 0.95)
        rep.correlated.emplace_back(m.param_names[static_cast<size_t>(fitted[static_cast<size_t>(a)])],
                                    m.param_names[static_cast<size_t>(fitted[static_cast<size_t>(b)])]);
    }
  // Base parameters (equation-error structure) at the output-error estimate.
  for (size_t k = 0; k < ee.pivots.size(); ++k) {
    BaseParameter bp = ee.base[k];
    const int pi = m.theta_index[static_cast<size_t>(ee.free_theta[static_cast<size_t>(ee.pivots[k])])];
    bp.value += p[static_cast<size_t>(pi)] - ee.params[static_cast<size_t>(pi)];
    for (int q = 0; q < nf; ++q)
      if (fitted[static_cast<size_t>(q)] == pi) bp.std_error = std::sqrt(std::max(0.0, Cv(q, q)));
    rep.base.push_back(bp);
  }
  return rep;
}

// Prediction on a held-out log: the model at `params` simulated over segments, only each segment's initial
// state fitted (it is not logged); RMS per signal and the trace for plotting.
struct Prediction {
  std::map<std::string, double> rms;
  FitTrace trace;
};

inline Prediction predict_log(const AnyModel& m, const FitLog& log, const std::vector<double>& params, const OutputErrorOptions& opt) {
  std::vector<Measured> sg = measured_signals(m, log);
  const Eigen::MatrixXd B = wheel_rate_map(m, params);
  const BodyKinematics kin = body_kinematics(m, params, log);
  ceres::Problem problem;
  std::vector<double> dummy = {params[0]};
  problem.AddParameterBlock(dummy.data(), 1);
  problem.SetParameterBlockConstant(dummy.data());
  std::vector<std::vector<double>> x0s;
  std::vector<SegmentCost*> costs;
  std::vector<LogSegment> segments = log_segments(m, log, kin, opt);
  x0s.reserve(segments.size());
  for (LogSegment& ls : segments) {
    x0s.push_back(std::move(ls.x0));
    SegmentCost* c = new SegmentCost(m, log, sg, ls.samples, {0}, params, B);
    c->max_step_ = opt.max_step;
    costs.push_back(c);
    problem.AddResidualBlock(c, nullptr, dummy.data(), x0s.back().data());
    if (!ls.constant.empty())
      problem.SetManifold(x0s.back().data(), new ceres::SubsetManifold(static_cast<int>(x0s.back().size()), ls.constant));
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.max_num_iterations = 50;
  so.num_threads = opt.threads > 0 ? opt.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  Prediction out;
  out.trace.file = log.file;
  for (const auto& ms : sg) out.trace.signals.push_back(ms.name);
  out.trace.logged.resize(sg.size());
  out.trace.predicted.resize(sg.size());
  std::map<std::string, std::pair<double, int>> acc;
  for (size_t q = 0; q < costs.size(); ++q) {
    std::vector<double> res(static_cast<size_t>(costs[q]->num_residuals()));
    const double* blocks[2] = {dummy.data(), x0s[q].data()};
    costs[q]->Evaluate(blocks, res.data(), nullptr);
    for (size_t r = 0; r < res.size(); ++r) {
      if (sg[r % sg.size()].missing_at(static_cast<size_t>(costs[q]->samples()[r / sg.size()]))) continue;
      auto& a = acc[sg[r % sg.size()].name];
      a.first += std::pow(res[r] * sg[r % sg.size()].sigma, 2);
      a.second += 1;
    }
    for (size_t k = 0; k < costs[q]->samples().size(); ++k) {
      const size_t j = static_cast<size_t>(costs[q]->samples()[k]);
      out.trace.t.push_back(log.t[j]);
      out.trace.rows.push_back(static_cast<int>(j));
      for (size_t g = 0; g < sg.size(); ++g) {
        out.trace.logged[g].push_back((*sg[g].values)[j]);
        out.trace.predicted[g].push_back((*sg[g].values)[j] + res[k * sg.size() + g] * sg[g].sigma);
      }
    }
  }
  for (const auto& [n, a] : acc) out.rms[n] = std::sqrt(a.first / std::max(1, a.second));
  unwrap_heading(out.trace, &log);
  return out;
}

// Open-loop prediction of a log nothing was fitted to: the model at `params` simulated once over the whole run
// from the log's first sample (pose and wheel angles as logged, at their first reading; unlogged ones 0, the
// body velocities from the smoothed log at t0) under the logged inputs. No state is fitted. `diverged`: the
// simulation left the finite numbers (its figures are then NaN).
struct OpenLoop {
  std::map<std::string, SignalFit> signals;
  FitTrace trace;
  bool diverged = false;
};

inline OpenLoop open_loop(const AnyModel& m, const FitLog& log, const std::vector<double>& params, const OutputErrorOptions& opt) {
  const std::vector<Measured> sg = measured_signals(m, log);  // sigma 1: residuals in signal units
  if (sg.empty()) throw std::invalid_argument("log " + log.file + " has no signal to compare with (wheel angles or rates, pose, body velocities)");
  const Eigen::MatrixXd B = wheel_rate_map(m, params);
  const BodyKinematics kin = body_kinematics(m, params, log);
  const int npose = m.nx - m.nz;  // the model's state layout: the pose, then the body velocities
  std::vector<double> x0(static_cast<size_t>(m.nx + m.nw), 0.0);
  for (int s = 0; s < npose; ++s) {
    const std::string& sn = m.state_names[static_cast<size_t>(s)];
    if (log.has(sn)) x0[static_cast<size_t>(s)] = log.at(sn)[first_reading(log, sn, 0, log.size() - 1)];
  }
  for (int a = 0; a < m.nz; ++a) x0[static_cast<size_t>(npose + a)] = kin.z[0][static_cast<size_t>(a)];
  for (int i = 0; i < m.nw; ++i) {
    const std::string a = "angle_" + m.wheel_names[static_cast<size_t>(i)];
    if (log.has(a)) x0[static_cast<size_t>(m.nx + i)] = log.at(a)[first_reading(log, a, 0, log.size() - 1)];
  }
  const double dt = (log.t.back() - log.t.front()) / static_cast<double>(log.size() - 1);
  const int stride = std::max(1, static_cast<int>(std::lround(opt.max_step / dt)));
  std::vector<int> samples;
  for (int j = 0; j < static_cast<int>(log.size()); j += stride) samples.push_back(j);
  SegmentCost cost(m, log, sg, samples, {}, params, B);
  cost.max_step_ = opt.max_step;
  std::vector<double> res(static_cast<size_t>(cost.num_residuals()));
  const double none = 0;
  const double* blocks[2] = {&none, x0.data()};
  OpenLoop out;
  out.diverged = !cost.Evaluate(blocks, res.data(), nullptr);
  if (out.diverged) std::fill(res.begin(), res.end(), std::nan(""));
  FitTrace& tr = out.trace;
  tr.file = log.file;
  for (const auto& ms : sg) tr.signals.push_back(ms.name);
  tr.logged.resize(sg.size());
  tr.predicted.resize(sg.size());
  for (size_t k = 0; k < samples.size(); ++k) {
    const size_t j = static_cast<size_t>(samples[k]);
    tr.t.push_back(log.t[j]);
    tr.rows.push_back(samples[k]);
    for (size_t g = 0; g < sg.size(); ++g) {
      tr.logged[g].push_back((*sg[g].values)[j]);
      tr.predicted[g].push_back((*sg[g].values)[j] + res[k * sg.size() + g]);
    }
  }
  unwrap_heading(tr, &log);
  out.signals = trace_fit(tr, log);
  return out;
}

}  // namespace omnigen
