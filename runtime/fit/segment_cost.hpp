// One multiple-shooting segment as a Ceres cost (not installed: the only header of the fit that names Ceres),
// and the problem the segments of several logs make together (the one place segments become residual blocks).
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <memory>
#include <vector>

#include "internal.hpp"

namespace omnigen::fit_detail {

// Samples of one segment of one log (every stride-th in [first, last]); unknowns = the fitted parameters and
// the segment's initial augmented state X0 = (the model's nx states, then the nw wheel angles). The residual of
// sample s and signal g is (prediction - logged) / sigma_g; its derivatives are those of the RK4 discretisation
// (the variational equations integrated alongside the state, with the generated jac_x and jac_p).
class SegmentCost : public ceres::CostFunction {
 public:
  SegmentCost(const AnyModel& m, const FitLog& log, std::vector<Measured> signals, std::vector<int> samples, std::vector<int> fitted,
              std::vector<double> params, Eigen::MatrixXd B, double max_step);

  // Thread-safe (Ceres evaluates segments in parallel): all work space is local to the call, sized once.
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

  const std::vector<int>& samples() const { return samples_; }
  void set_sigma(size_t signal, double sigma) { sig_[signal].sigma = sigma; }

 private:
  template <int NX, int NZ>
  bool evaluate(double const* const* parameters, double* residuals, double** jacobians) const;

  const AnyModel& m_;
  const FitLog& log_;
  std::vector<Measured> sig_;
  std::vector<int> samples_, fitted_;
  std::vector<double> params_;
  Eigen::MatrixXd B_;
  double max_step_;
  int n_;  // nx + nw
  std::vector<const double*> inputs_;
};

// The segments of several logs over one parameter block `theta` (the fitted parameters, or a constant dummy for
// a prediction, where only the initial states are fitted).
struct ShootingProblem {
  struct Segment {
    std::vector<double> x0;     // the segment's initial augmented state (a parameter block)
    SegmentCost* cost;          // owned by the problem
    size_t log;                 // index of its log
    std::vector<int> constant;  // components of x0 held (unmeasured pose and angles)
  };
  explicit ShootingProblem(const ceres::Problem::Options& po = {}) : problem(po) {}
  ceres::Problem problem;
  std::vector<Segment> segments;

  // Every segment of `log` (log_segments) as a residual block over theta and its own initial state, in the
  // order of the log: `fitted` parameters (indices into params) are the entries of theta; `B` the wheel-rate
  // map at the parameters the measurement maps use; `loss` may be null (plain least squares).
  void add_log(const AnyModel& m, const FitLog& log, size_t index, const std::vector<Measured>& signals, const BodyKinematics& kin,
               const std::vector<int>& fitted, const std::vector<double>& params, const Eigen::MatrixXd& B, const OutputErrorOptions& opt,
               double* theta, ceres::LossFunction* loss);

  // Residuals (and, with Jt and Jx, the Jacobians in theta and in the initial state, row-major) of a segment.
  std::vector<double> residuals(const Segment& s, const double* theta, double* Jt = nullptr, double* Jx = nullptr) const;
};

// The solver options of every fit: the segments' initial states eliminated first (Schur complement), threads.
ceres::Solver::Options solver_options(const OutputErrorOptions& opt, int max_iterations);

}  // namespace omnigen::fit_detail
