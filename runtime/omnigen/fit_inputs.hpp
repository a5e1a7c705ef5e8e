// Predicted inputs (issue 16): for a log, the inputs the model at `params` needs to produce the logged motion. The
// body velocities and accelerations come from the smoothed log (body_kinematics, as the equation error uses them);
// the generated inverse_dynamics turns them into inputs through the body friction, the axle friction and the
// actuator law (currents, voltages, PWM or torques; for more than three wheels the minimum-norm torques). Compared
// with the logged inputs by RMS and R^2 (trace_fit), per input and pooled over the inputs. For current-driven
// robots this is what a motor-current model is judged by.
// Part of the compiled library omnigen::fit (runtime/fit/inputs.cpp).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "omnigen/fit.hpp"

namespace omnigen {

struct InputPrediction {
  FitTrace trace;                         // signals = the model's inputs; logged and predicted per sample
  std::map<std::string, SignalFit> fit;   // per input
  SignalFit pooled;                       // over all inputs together
};

// Over every signal of every trace together (one R^2 for all currents of all logs, say).
SignalFit pooled_signal_fit(const std::vector<const FitTrace*>& traces);

// `t_from`: only samples at least this long after the log's first sample (e.g. 2 s: the steady state). The first
// and last `half` samples (one-sided derivatives) and samples whose input is missing are left out.
InputPrediction predict_inputs(const AnyModel& m, const FitLog& log, const std::vector<double>& params, double t_from = 0);

}  // namespace omnigen
