// A whole identification run as `omnisim fit` makes it, for C++ users too: the fit of the free parameters to
// some logs (fit_parameters, or nothing fitted), each held-out log predicted open loop from its first sample and
// with segment restarts, and the inputs the fitted model predicts for every log; the report as text (for people)
// or JSON (docs/conventions.md section 7). Part of the compiled library omnigen::fit (runtime/fit/report.cpp).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "omnigen/fit.hpp"
#include "omnigen/fit_inputs.hpp"

namespace omnigen {

struct FitRequest {
  std::vector<FitLog> logs;          // fitted
  std::vector<FitLog> validation;    // held out: predicted at the estimate, nothing fitted to them
  std::vector<std::string> free;     // parameters to estimate; empty: nothing fitted (the reference is evaluated)
  std::vector<double> reference;     // every parameter: the start, and the value of those not estimated
  OutputErrorOptions options;
  double inputs_from = 0;            // s after each log's start: the samples the predicted inputs are judged on
  bool equation_error_only = false;  // stop after the equation error (no output error)
};

// The figures of one log in the report.
struct LogFigures {
  std::string file;
  int dropped_rows = 0;
  std::map<std::string, int> missing_samples;  // per signal with a missing-reading mask
  std::map<std::string, SignalFit> signals;    // fitted log: segment restart; validation: open loop
  FitTrace trace;                              // the same, sample by sample
  InputPrediction inputs;
  bool diverged = false;                       // validation: the open-loop simulation diverged
  std::map<std::string, double> segment_restart;  // validation: RMS with each segment from a fitted state
};

struct FitReport {
  std::string model;
  std::vector<std::string> free;  // as requested (empty: nothing fitted)
  FitResult result;
  std::vector<LogFigures> fitted, validation;
  SignalFit validation_inputs;    // predicted inputs over every validation log and input together
  std::map<std::string, SignalFit> validation_pooled;  // open loop per signal over every validation log
  double huber = 0, segment_seconds = 2, inputs_from = 0;

  std::string text() const;  // for people (the caller makes it safe for a terminal)
  std::string json() const;  // one line; every string escaped, a name that is not UTF-8 gets U+FFFD
};

// Runs the request on model m. Throws std::invalid_argument for what the logs or the request cannot give.
FitReport identify(const AnyModel& m, const FitRequest& request);

}  // namespace omnigen
