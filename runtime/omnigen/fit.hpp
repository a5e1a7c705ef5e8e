// Identification of inertia, friction and motor parameters from logged runs (issue 6): the interface of the
// compiled library omnigen::fit (sources in runtime/fit/; Ceres is used there only, never in this header).
//
// 1. equation_error(): body velocities and accelerations from the logged wheel angles / rates or pose (local
//    cubic fits, smoothing_half_width), the generated regressor stacked over the samples, and linear least
//    squares for the free parameters the equations are linear in. Columns that are combinations of earlier
//    columns (in theta order) are found numerically on the data; those parameters are not separately
//    identifiable: they stay at their reference values and the combination (a base parameter) is reported.
// 2. fit_parameters(): the model simulated from candidate parameters and compared with the logged signals
//    (Ceres, Levenberg-Marquardt). Multiple shooting: the log is cut into segments, each with its own initial
//    state among the unknowns, so a poor start does not diverge over the whole run. Gradients are exact
//    derivatives of the RK4 discretisation: the variational equations integrated with the generated jac_x and
//    jac_p (no numeric differentiation). Lower bounds keep every free parameter >= 0. Starts from (1).
//    Standard errors from the Gauss-Newton information of the parameters with the segments' initial states
//    eliminated, residuals weighted by the per-signal RMS.
// The state layout is the model's (AnyModel from the header's table): nx states, the last nz of them the body
// velocities and the first nx - nz the pose, then one angle per wheel in the simulated (augmented) state.
// The report of a whole fit (validation, predicted inputs, text and JSON): omnigen/fit_report.hpp.
#pragma once

#include <Eigen/Dense>

#include <map>
#include <string>
#include <utility>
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
void unwrap_heading(FitTrace& tr, const FitLog* log = nullptr);

// How well a predicted signal follows the logged one, over the samples that have a reading: RMS of the error,
// the NRMSE fit 100 (1 - |y - yhat| / |y - mean y|) of system-identification tools (100: perfect; 0: no better
// than the mean; negative: worse) and R^2 = 1 - |y - yhat|^2 / |y - mean y|^2.
struct SignalFit {
  double rms = 0, nrmse_fit = 0, r2 = 0;
  int samples = 0;
};

std::map<std::string, SignalFit> trace_fit(const FitTrace& tr, const FitLog& log);

// Per signal, over the samples of several traces together (the pooled figures of several validation logs).
std::map<std::string, SignalFit> pooled_fit(const std::vector<FitTrace>& traces, const std::vector<FitLog>& logs);

// What fit_parameters() estimated.
struct FitResult {
  std::vector<std::string> free;            // as requested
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
// Body velocities z (the model's nz body velocities: v1, v2, omega on the plane) and their derivatives.

struct BodyKinematics {
  std::vector<std::vector<double>> z, zdot;  // [sample][nz]
  std::string source;  // "wheel angles", "wheel rates", "pose"
  int half = 3;        // smoothing half-width (samples): the first and last `half` samples have biased derivatives
  int despiked = 0;    // samples replaced as spikes
};

// Wheel-rate map B (nw x nz) at parameters p: rates = B z.
Eigen::MatrixXd wheel_rate_map(const AnyModel& m, const std::vector<double>& p);

// Whether the log has prefix + w for every wheel w.
bool has_all(const FitLog& log, const std::string& prefix, const std::vector<std::string>& wheels);

// `remove_spikes`: the logged signals are despiked (fit_signals.hpp) before they are differentiated.
BodyKinematics body_kinematics(const AnyModel& m, const std::vector<double>& p, const FitLog& log, bool remove_spikes = false);

// ------------------------------------------------------------------------------------------------------------
// Equation error.

struct EquationErrorResult {
  std::vector<int> free_theta;      // theta columns that are free, in theta order
  std::vector<int> pivots;          // positions in free_theta that are base columns
  std::vector<int> dependent;       // positions in free_theta held at their reference value
  Eigen::MatrixXd C;                // column dependent[j] = sum_k C(k, j) column pivots[k]
  std::vector<BaseParameter> base;  // one per pivot
  std::vector<double> params;       // reference parameters with the pivots estimated
  std::vector<double> rms;          // residual RMS of each of the nz equations
  int rows = 0;
  int rejected = 0;                 // rows dropped as outliers
  int despiked = 0;                 // logged samples replaced as spikes before differentiation
};

// `free`: parameter indices (into p) to estimate; those not in theta are left at `reference`.
// `reject_outliers`: rows whose first-pass residual exceeds 4 robust sigmas of their equation are dropped in
// the second pass (a glitch in a logged signal spoils its smoothing window; the rest of the log stays).
EquationErrorResult equation_error(const AnyModel& m, const std::vector<FitLog>& logs, const std::vector<int>& free,
                                   const std::vector<double>& reference, bool reject_outliers = false);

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

// The free parameters' estimates with standard errors, from the logs; `reference` = values of everything not
// estimated (and the starting point of the equation-error fit). Throws std::invalid_argument for a parameter
// that is unknown or geometry, or logs the fit cannot use.
FitResult fit_parameters(const AnyModel& m, const std::vector<FitLog>& logs, const std::vector<std::string>& free,
                         const std::vector<double>& reference, const OutputErrorOptions& opt = {});

// Prediction on a held-out log: the model at `params` simulated over segments, only each segment's initial
// state fitted (it is not logged); RMS per signal and the trace for plotting.
struct Prediction {
  std::map<std::string, double> rms;
  FitTrace trace;
};

Prediction predict_log(const AnyModel& m, const FitLog& log, const std::vector<double>& params, const OutputErrorOptions& opt);

// Open-loop prediction of a log nothing was fitted to: the model at `params` simulated once over the whole run
// from the log's first sample (pose and wheel angles as logged, at their first reading; unlogged ones 0, the
// body velocities from the smoothed log at t0) under the logged inputs. No state is fitted. `diverged`: the
// simulation left the finite numbers (its figures are then NaN).
struct OpenLoop {
  std::map<std::string, SignalFit> signals;
  FitTrace trace;
  bool diverged = false;
};

OpenLoop open_loop(const AnyModel& m, const FitLog& log, const std::vector<double>& params, const OutputErrorOptions& opt);

}  // namespace omnigen
