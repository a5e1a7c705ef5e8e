// A whole identification run and its report as text and JSON (omnigen/fit_report.hpp).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "omnigen/fit_report.hpp"

namespace omnigen {

namespace {

// Nothing fitted (free none): the given parameters, each fitted log's segment-restart residuals as the fit would
// see them.
FitResult evaluate_reference(const AnyModel& m, const FitRequest& rq) {
  FitResult r;
  r.params = rq.reference;
  r.converged = true;
  r.message = "nothing fitted (--free none)";
  std::map<std::string, std::pair<double, int>> acc;
  for (const auto& log : rq.logs) {
    const Prediction p = predict_log(m, log, rq.reference, rq.options);
    r.traces.push_back(p.trace);
    for (const auto& [n, f] : trace_fit(p.trace, log)) acc[n].first += f.rms * f.rms * f.samples, acc[n].second += f.samples;
  }
  for (const auto& [n, a] : acc) r.residual_rms[n] = std::sqrt(a.first / std::max(1, a.second));
  return r;
}

FitResult estimate(const AnyModel& m, const FitRequest& rq) {
  if (rq.free.empty()) return evaluate_reference(m, rq);
  OutputErrorOptions opt = rq.options;
  if (rq.equation_error_only) opt.max_iterations = 0;
  FitResult r = fit_parameters(m, rq.logs, rq.free, rq.reference, opt);
  if (rq.equation_error_only) r.converged = true, r.message = "equation error only (--equation-error): the regressor's least squares, no output error";
  return r;
}

// What every log of the report has: its name, dirt, and the predicted inputs at the estimate.
LogFigures figures_of(const AnyModel& m, const FitLog& log, const std::vector<double>& params, double inputs_from) {
  LogFigures f;
  f.file = log.file;
  f.dropped_rows = log.dropped_rows;
  for (const auto& [n, mask] : log.missing) f.missing_samples[n] = log.missing_count(n);
  f.inputs = predict_inputs(m, log, params, inputs_from);
  return f;
}

// A held-out log: open loop from its first sample, and segment restarts (not a prediction) besides.
LogFigures validate(const AnyModel& m, const FitLog& log, const std::vector<double>& params, const FitRequest& rq) {
  LogFigures f = figures_of(m, log, params, rq.inputs_from);
  const OpenLoop open = open_loop(m, log, params, rq.options);
  f.signals = open.signals;
  f.trace = open.trace;
  f.diverged = open.diverged;
  f.segment_restart = predict_log(m, log, params, rq.options).rms;
  return f;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string dirty_text(const LogFigures& f) {
  std::string s;
  if (f.dropped_rows > 0) s += " " + std::to_string(f.dropped_rows) + " row(s) dropped (time not increasing);";
  for (const auto& [n, count] : f.missing_samples)
    if (count > 0) s += " " + std::to_string(count) + " sample(s) of " + n + " missing;";
  return s.empty() ? s : " (" + s.substr(1, s.size() - 2) + ")";
}

std::string text_fit(const std::map<std::string, SignalFit>& f) {
  std::string s;
  for (const auto& [n, v] : f) s += "  " + n + ": RMS " + num(v.rms) + ", NRMSE fit " + num(v.nrmse_fit) + " %, R^2 " + num(v.r2) + "\n";
  return s;
}

std::string text_inputs(const InputPrediction& p) {
  std::string s;
  for (const auto& [n, v] : p.fit) s += "    " + n + ": RMS " + num(v.rms) + ", R^2 " + num(v.r2) + "\n";
  return s + "    all inputs together: RMS " + num(p.pooled.rms) + ", R^2 " + num(p.pooled.r2) + " (" +
         std::to_string(p.pooled.samples) + " samples)\n";
}

std::string text_rms(const std::map<std::string, double>& rms) {
  std::string s;
  for (const auto& [n, v] : rms) s += " " + n + " " + num(v);
  return s;
}

using Json = nlohmann::ordered_json;

Json fit_json(const std::map<std::string, SignalFit>& f) {
  Json j = Json::object();
  for (const auto& [n, v] : f) j[n] = {{"rms", v.rms}, {"nrmse_fit", v.nrmse_fit}, {"r2", v.r2}};
  return j;
}

Json input_json(const InputPrediction& p) {
  Json j = Json::object();
  for (const auto& [n, v] : p.fit) j[n] = {{"rms", v.rms}, {"r2", v.r2}};
  return j;
}

Json missing_json(const LogFigures& f) {
  Json j = Json::object();
  for (const auto& [n, count] : f.missing_samples) j[n] = count;
  return j;
}

}  // namespace

FitReport identify(const AnyModel& m, const FitRequest& rq) {
  FitReport rep;
  rep.model = m.name;
  rep.free = rq.free;
  rep.huber = rq.options.huber;
  rep.segment_seconds = rq.options.segment_seconds;
  rep.inputs_from = rq.inputs_from;
  rep.result = estimate(m, rq);
  const std::vector<double>& p = rep.result.params;
  for (size_t L = 0; L < rq.logs.size(); ++L) {
    LogFigures f = figures_of(m, rq.logs[L], p, rq.inputs_from);
    f.trace = rep.result.traces[L];
    f.signals = trace_fit(f.trace, rq.logs[L]);
    rep.fitted.push_back(std::move(f));
  }
  std::vector<FitTrace> open;
  std::vector<const FitTrace*> inputs;
  for (const auto& log : rq.validation) rep.validation.push_back(validate(m, log, p, rq));
  for (const auto& v : rep.validation) open.push_back(v.trace), inputs.push_back(&v.inputs.trace);
  if (!rq.validation.empty()) rep.validation_inputs = pooled_signal_fit(inputs);
  if (rq.validation.size() > 1) rep.validation_pooled = pooled_fit(open, rq.validation);
  return rep;
}

std::string FitReport::text() const {
  const FitResult& r = result;
  const std::string inputs_when = " (inverse dynamics along the smoothed logged motion" +
                                  (inputs_from > 0 ? ", t >= " + num(inputs_from) + " s" : std::string()) + ")";
  std::ostringstream o;
  o << "fit of " << model << " to " << fitted.size() << " log(s): " << (r.converged ? "converged" : "NOT converged") << " after "
    << r.iterations << " iterations (" << r.message << ")\n";
  for (size_t q = 0; q < free.size(); ++q) {
    // A parameter the data cannot separate is not estimated: say so rather than print "+- 0".
    const bool held = std::find(r.unidentifiable.begin(), r.unidentifiable.end(), free[q]) != r.unidentifiable.end();
    o << "  " << free[q] << " = " << num(r.estimate[q])
      << (held ? std::string(" (held at its reference value: not separately identifiable)") : " +- " + num(r.std_error[q])) << "\n";
  }
  if (!r.base.empty()) o << "base parameters (what the data determines):\n";
  for (const auto& b : r.base) o << "  " << b.formula << " = " << num(b.value) << " +- " << num(b.std_error) << "\n";
  if (!r.unidentifiable.empty()) {
    o << "not separately identifiable:";
    for (const auto& u : r.unidentifiable) o << " " << u;
    o << " (only the combinations above; the rest held at their reference values)\n";
  }
  for (const auto& [a, b] : r.correlated) o << "correlation |" << a << ", " << b << "| > 0.95\n";
  if (huber > 0)
    o << "outliers: " << r.outliers << " residuals beyond " << num(huber) << " sigma (down-weighted), " << r.equation_outliers
      << " equation-error rows dropped\n";
  o << "residual RMS (the fit's own, segment restart: each " << num(segment_seconds) << " s segment from a fitted state):"
    << text_rms(r.residual_rms) << "\n";
  for (const auto& f : fitted) {
    o << "fit log " << f.file << dirty_text(f) << ", segment restart:\n" << text_fit(f.signals);
    o << "  predicted inputs" << inputs_when << ":\n" << text_inputs(f.inputs);
  }
  for (const auto& v : validation) {
    o << "validation " << v.file << dirty_text(v) << ", open loop from the first sample" << (v.diverged ? " (DIVERGED)" : "") << ":\n"
      << text_fit(v.signals);
    o << "  segment restart RMS (not a prediction):" << text_rms(v.segment_restart) << "\n";
    o << "  predicted inputs" << inputs_when << ":\n" << text_inputs(v.inputs);
  }
  if (!validation.empty())
    o << "validation, predicted inputs" << inputs_when << ", pooled over " << validation.size() << " log(s) and every input: RMS "
      << num(validation_inputs.rms) << ", R^2 " << num(validation_inputs.r2) << " (" << validation_inputs.samples << " samples)\n";
  if (validation.size() > 1) o << "validation, open loop, pooled over " << validation.size() << " logs:\n" << text_fit(validation_pooled);
  return o.str();
}

// JSON is read by programs: each double itself (nlohmann writes the shortest text that reads back as it).
std::string FitReport::json() const {
  const FitResult& r = result;
  Json j;
  j["model"] = model;
  j["estimates"] = Json::object();
  j["std_errors"] = Json::object();
  for (size_t k = 0; k < free.size(); ++k) j["estimates"][free[k]] = r.estimate[k], j["std_errors"][free[k]] = r.std_error[k];
  j["base_parameters"] = Json::array();
  for (const auto& b : r.base) j["base_parameters"].push_back({{"formula", b.formula}, {"value", b.value}, {"std_error", b.std_error}});
  j["unidentifiable"] = r.unidentifiable;
  j["correlated"] = Json::array();
  for (const auto& [a, b] : r.correlated) j["correlated"].push_back(Json::array({a, b}));
  j["residual_rms"] = Json::object();
  for (const auto& [n, v] : r.residual_rms) j["residual_rms"][n] = v;
  if (huber > 0) j["outliers"] = {{"huber", huber}, {"residuals", r.outliers}, {"equation_rows", r.equation_outliers}};
  j["fit"] = Json::array();
  for (const auto& f : fitted)
    j["fit"].push_back({{"file", f.file}, {"signals", fit_json(f.signals)}, {"inputs", input_json(f.inputs)}, {"dropped_rows", f.dropped_rows},
                        {"missing_samples", missing_json(f)}});
  j["validation"] = Json::array();
  for (const auto& v : validation) {
    Json e = {{"file", v.file}, {"signals", fit_json(v.signals)}, {"inputs", input_json(v.inputs)}, {"diverged", v.diverged},
              {"dropped_rows", v.dropped_rows}, {"missing_samples", missing_json(v)}, {"segment_restart", Json::object()}};
    for (const auto& [n, x] : v.segment_restart) e["segment_restart"][n] = {{"rms", x}};
    j["validation"].push_back(e);
  }
  if (!validation.empty())
    j["validation_inputs_pooled"] = {{"rms", validation_inputs.rms}, {"r2", validation_inputs.r2}, {"samples", validation_inputs.samples}};
  j["inputs_from"] = inputs_from;
  j["iterations"] = r.iterations;
  j["converged"] = r.converged;
  j["message"] = r.message;
  return j.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace omnigen
