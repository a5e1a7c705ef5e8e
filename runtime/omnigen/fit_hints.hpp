// What to look at when a fit does not converge: the start of each log against the model's own prediction.
//
// The first second of each log (at least the samples the smoothing needs; shorter if the prediction diverges) is simulated open loop at the
// reference parameters from its first sample under the logged inputs (open_loop, fit.hpp). Per group of signals
// (wheel angles, wheel rates, heading, yaw rate, positions, body velocities) the logged change from the first
// sample is compared with the predicted change (RMS over the window, pooled over the group's signals and the
// logs). A ratio within a factor 1.7 of a unit factor names the unit (57.3: degrees read as radians; 1000: millimetres as metres;
// 9.55: rpm as rad/s; 1/6.28: revolutions); every group off by the same factor points at the inputs or the
// parameters; a signal moving against its prediction points at a sign. A log that starts at rest shows the unit
// factor exactly (its start velocity, in the same wrong unit, is then 0).
// Part of the compiled library omnigen::fit (runtime/fit/hints.cpp).
#pragma once

#include <string>
#include <vector>

#include "omnigen/fit.hpp"

namespace omnigen {

// Advice, one line each (no trailing newline). `causes` are specific (a unit, a sign, the time step, inputs that
// move nothing): worth printing even after a fit that converged, whose parameters then absorb the wrong unit (a
// log in mN m fits a platform 1000x heavier). `general` is for a fit that did not converge.
struct FitHints {
  std::string summary;  // the ratio per group; empty when nothing could be compared
  std::vector<std::string> causes, general;
};

// `params` are the reference (starting) parameters.
FitHints fit_hints(const AnyModel& m, const std::vector<FitLog>& logs, const std::vector<double>& params, const OutputErrorOptions& opt);

}  // namespace omnigen
