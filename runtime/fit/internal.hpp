// Pieces the identification sources share (not installed; no Ceres): the measured signals of a log, the
// multiple-shooting segments of a log, and small helpers over missing readings.
#pragma once

#include <string>
#include <vector>

#include "omnigen/fit.hpp"

namespace omnigen::fit_detail {

// Samples within `half` rows of a missing one (their smoothing window reaches it); all 0 without a mask.
std::vector<char> near_missing(const std::vector<char>* missing, size_t n, int half);

// The first sample in [from, to] with a reading of `name` (or `from` if there is none).
size_t first_reading(const FitLog& log, const std::string& name, size_t from, size_t to);

// A number for a formula, 6 significant digits.
std::string format_number(double v);

// The measured signals of a log the simulation is compared with.
struct Measured {
  enum Kind { state, wheel_angle, wheel_rate };
  std::string name;
  Kind kind;
  int index;                 // state: x[index]; wheel_angle: augmented state nx + index; wheel_rate: wheel index
  const std::vector<double>* values;
  double sigma = 1;
  const std::vector<char>* missing = nullptr;  // samples without a reading (FitLog::missing), or none
  bool heading = false;      // the residual is taken modulo 2 pi (phi)
  bool missing_at(size_t j) const { return missing && (*missing)[j] != 0; }
};

// Wheel angles (else rates) of every wheel the log has, then every state the log has.
std::vector<Measured> measured_signals(const AnyModel& m, const FitLog& log);

// measured_signals with each signal's noise scale: the deviation from a local cubic fit, floored at 1e-9 of the
// signal's range. Throws for a log without any signal or a signal without a reading.
std::vector<Measured> measured_with_noise(const AnyModel& m, const FitLog& log);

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

std::vector<LogSegment> log_segments(const AnyModel& m, const FitLog& log, const BodyKinematics& kin, const OutputErrorOptions& opt);

// A trace of the given signals with no sample yet.
FitTrace empty_trace(const std::string& file, const std::vector<Measured>& signals);

// Appends the samples of one segment to its log's trace: logged, and predicted = logged + residual x sigma
// (residuals [sample][signal], in units of each signal's sigma).
void append_samples(FitTrace& tr, const FitLog& log, const std::vector<Measured>& signals, const std::vector<int>& samples,
                    const std::vector<double>& residuals);

}  // namespace omnigen::fit_detail
