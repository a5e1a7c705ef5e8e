// omnisim fit --model M|SPEC.yaml --log F.csv [--log ...] [--map F.yaml] --free p1,p2,...|none [--validate F.csv ...] [--json]
//             [--set k=v,...] [--segment S] [--robust | --huber K] [--plot F.png|svg] [--progress | --quiet]
// Equation-error then output-error identification (runtime/omnigen/fit.hpp); prints the report as text or JSON
// (docs/conventions.md section 7). Bad input: exit status 2 with file:line:column; a fit that does not converge: the
// report says so with Ceres' message and the exit status is 1.
#include "fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "omnigen/atomic_file.hpp"
#include "omnigen/fit.hpp"
#include "omnigen/fit_hints.hpp"
#include "omnigen/fit_inputs.hpp"
#include "omnigen/fit_log_io.hpp"
#include <nlohmann/json.hpp>

#include "models.hpp"
#include "options.hpp"
#include "plot.hpp"
#include "safe_text.hpp"


namespace {

const char* kFitUsage =
    "usage: omnisim fit --model M --log F.csv [--log F2.csv ...] [--map F.yaml] --free p1,p2,...|none\n"
    "                   [--validate F.csv ...] [--set k=v,...] [--segment SECONDS] [--max-iterations N]\n"
    "                   [--robust | --huber K] [--plot F.png|F.svg] [--progress | --quiet] [--json]\n"
    "                   [--inputs-from SECONDS] [--save-predictions DIR] [--equation-error]\n"
    "  M: a compiled-in model (omnisim list) or the path of a spec (derived, compiled and cached on first use).\n"
    "  Fits the free parameters (masses, inertias, friction, motor constants) to logged runs: equation error on\n"
    "  the regressor for a start, then output error with Ceres (multiple shooting). --map renames columns and\n"
    "  converts units (see docs/fit.md); its fit: {free, set, robust, segment} block is the recommended fit,\n"
    "  used for each of --free, --set (entry by entry), --robust and --segment not given. --validate\n"
    "  (repeatable) simulates each held-out log open loop from its first sample under its logged inputs (RMS,\n"
    "  NRMSE fit, R^2 per signal; the segment-restart RMS besides).\n"
    "  --free none fits nothing: the parameters as given (--set) are evaluated on the logs and validated.\n"
    "  --robust rejects outliers (Huber loss beyond 3 noise sigmas, --huber K for another threshold; equation-\n"
    "  error rows beyond 4 RMS dropped). --plot draws logged versus predicted signals for every log.\n"
    "  Predicted inputs: per log, the inputs the fitted model needs for the smoothed logged motion (inverse\n"
    "  dynamics through friction and actuators) against the logged ones (RMS, R^2), from --inputs-from seconds\n"
    "  after each log's start (default 0). --save-predictions DIR writes DIR/<log stem>.csv per log: t, each\n"
    "  signal and <signal>_pred (open loop for --validate logs), each input and <input>_pred.\n"
    "  --equation-error stops after the equation error (least squares of the inputs' equations on the regressor).\n"
    "  Progress: a line per iteration on stderr once the fit runs longer than 2 s (--progress: from the start,\n"
    "  --quiet: never).\n";


struct Usage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

using omnigen::safe_text::for_terminal;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

// JSON is read by programs: the double itself (nlohmann writes the shortest text that reads back as it).
double rounded(double v) { return v; }

using Json = nlohmann::ordered_json;

Json fit_json(const std::map<std::string, omnigen::SignalFit>& f, bool full) {
  Json j = Json::object();
  for (const auto& [n, v] : f) {
    j[n] = {{"rms", rounded(v.rms)}};
    if (full) j[n]["nrmse_fit"] = rounded(v.nrmse_fit), j[n]["r2"] = rounded(v.r2);
  }
  return j;
}

Json missing_json(const omnigen::FitLog& log) {
  Json j = Json::object();
  for (const auto& [n, mask] : log.missing) j[n] = log.missing_count(n);
  return j;
}

// Per signal, over the samples of several traces together (the pooled figures of the validation logs).
std::map<std::string, omnigen::SignalFit> pooled_fit(const std::vector<omnigen::FitTrace>& traces, const std::vector<omnigen::FitLog>& logs) {
  omnigen::FitTrace all;
  std::map<std::string, size_t> index;
  omnigen::FitLog none;
  for (size_t L = 0; L < traces.size(); ++L)
    for (size_t g = 0; g < traces[L].signals.size(); ++g) {
      const std::string& n = traces[L].signals[g];
      if (!index.count(n)) index[n] = index.size(), all.signals.push_back(n), all.logged.emplace_back(), all.predicted.emplace_back();
      for (size_t j = 0; j < traces[L].t.size(); ++j)
        if (!logs[L].is_missing(n, static_cast<size_t>(traces[L].rows[j]))) {
          all.logged[index[n]].push_back(traces[L].logged[g][j]);
          all.predicted[index[n]].push_back(traces[L].predicted[g][j]);
        }
    }
  std::map<std::string, omnigen::SignalFit> out;
  for (size_t g = 0; g < all.signals.size(); ++g) {
    omnigen::FitTrace one;
    one.signals = {all.signals[g]};
    one.logged = {all.logged[g]};
    one.predicted = {all.predicted[g]};
    one.t.assign(all.logged[g].size(), 0.0);
    out[all.signals[g]] = omnigen::trace_fit(one, none).at(all.signals[g]);
  }
  return out;
}

std::string text_fit(const std::map<std::string, omnigen::SignalFit>& f) {
  std::string s;
  for (const auto& [n, v] : f) s += "  " + n + ": RMS " + num(v.rms) + ", NRMSE fit " + num(v.nrmse_fit) + " %, R^2 " + num(v.r2) + "\n";
  return s;
}

std::string dirty_text(const omnigen::FitLog& log) {
  std::string s;
  if (log.dropped_rows > 0) s += " " + std::to_string(log.dropped_rows) + " row(s) dropped (time not increasing);";
  for (const auto& [n, mask] : log.missing)
    if (log.missing_count(n) > 0) s += " " + std::to_string(log.missing_count(n)) + " sample(s) of " + n + " missing;";
  return s.empty() ? s : " (" + s.substr(1, s.size() - 2) + ")";
}

Json input_json(const omnigen::InputPrediction& p) {
  Json j = Json::object();
  for (const auto& [n, v] : p.fit) j[n] = {{"rms", rounded(v.rms)}, {"r2", rounded(v.r2)}};
  return j;
}

std::string text_inputs(const omnigen::InputPrediction& p) {
  std::string s;
  for (const auto& [n, v] : p.fit) s += "    " + n + ": RMS " + num(v.rms) + ", R^2 " + num(v.r2) + "\n";
  return s + "    all inputs together: RMS " + num(p.pooled.rms) + ", R^2 " + num(p.pooled.r2) + " (" +
         std::to_string(p.pooled.samples) + " samples)\n";
}

// DIR/<stem>.csv: t, each signal and <signal>_pred, each input and <input>_pred, one row per log row; a value
// the prediction does not have at that row (between the compared samples, a missing reading) is empty.
void save_predictions(const std::string& dir, const omnigen::FitLog& log, const omnigen::FitTrace& signals, const omnigen::InputPrediction& inputs) {
  std::map<int, size_t> srow, irow;
  for (size_t k = 0; k < signals.rows.size(); ++k) srow[signals.rows[k]] = k;
  for (size_t k = 0; k < inputs.trace.rows.size(); ++k) irow[inputs.trace.rows[k]] = k;
  std::ostringstream f;
  f.precision(10);
  f << "t";
  for (const auto& n : signals.signals) f << "," << n << "," << n << "_pred";
  for (const auto& n : inputs.trace.signals) f << "," << n << "," << n << "_pred";
  f << "\n";
  auto cell = [&](bool have, double v) {
    f << ",";
    if (have && std::isfinite(v)) f << v;
  };
  for (size_t j = 0; j < log.size(); ++j) {
    f << log.t[j];
    const auto s = srow.find(static_cast<int>(j));
    for (size_t g = 0; g < signals.signals.size(); ++g) {
      const bool have = !log.is_missing(signals.signals[g], j);
      cell(have && log.has(signals.signals[g]), log.has(signals.signals[g]) ? log.at(signals.signals[g])[j] : 0.0);
      cell(have && s != srow.end(), s != srow.end() ? signals.predicted[g][s->second] : 0.0);
    }
    const auto i = irow.find(static_cast<int>(j));
    for (size_t g = 0; g < inputs.trace.signals.size(); ++g) {
      cell(!log.is_missing(inputs.trace.signals[g], j), log.at(inputs.trace.signals[g])[j]);
      cell(i != irow.end(), i != irow.end() ? inputs.trace.predicted[g][i->second] : 0.0);
    }
    f << "\n";
  }
  omnigen::write_file_atomically(std::filesystem::path(dir) / (std::filesystem::path(log.file).stem().string() + ".csv"), f.str());
}

// Writes each trace as t, then logged and predicted per signal, into a scratch folder and draws them. A sample
// without a reading (logs[L] marks it missing) is written as NaN: gnuplot leaves a gap there.
void plot_traces(const std::vector<omnigen::FitTrace>& traces, const std::vector<const omnigen::FitLog*>& logs_of, size_t n_training,
                 const std::string& out, const std::string& title) {
  std::string dir_template = (std::filesystem::temp_directory_path() / "omnisim-fit-plot-XXXXXX").string();
  const char* dir = mkdtemp(dir_template.data());
  if (!dir) throw std::runtime_error("cannot create a scratch folder for --plot");
  std::vector<omnisim::FitPlotLog> logs;
  for (size_t L = 0; L < traces.size(); ++L) {
    const omnigen::FitTrace& tr = traces[L];
    omnisim::FitPlotLog pl;
    pl.label = std::string(L < n_training ? "fit " : "validation ").append(std::filesystem::path(tr.file).filename().string());
    pl.csv = std::string(dir).append("/log").append(std::to_string(L)).append(".csv");
    pl.signals = tr.signals;
    std::ofstream f(pl.csv);
    f.precision(10);
    for (size_t j = 0; j < tr.t.size(); ++j) {
      f << tr.t[j];
      for (size_t g = 0; g < tr.signals.size(); ++g) {
        if (logs_of[L]->is_missing(tr.signals[g], static_cast<size_t>(tr.rows[j]))) f << ",NaN,NaN";
        else f << "," << tr.logged[g][j] << "," << tr.predicted[g][j];
      }
      f << "\n";
    }
    logs.push_back(pl);
  }
  try {
    omnisim::plot_fit(logs, out, title);
  } catch (...) {
    std::filesystem::remove_all(dir);
    throw;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

int cmd_fit(const std::vector<std::string>& argv) {
  try {
    std::string model, map_file, plot, save_dir;
    double inputs_from = 0;
    std::vector<std::string> logs, free, sets, validate;
    bool json = false, progress = false, quiet = false, free_given = false, robust_given = false, segment_given = false;
    double segment = 2.0, huber = 0;
    int max_iterations = 100;
    bool equation_only = false;  // --equation-error: the least-squares fit on the regressor only (no output error)
    for (size_t i = 0; i < argv.size(); ++i) {
      const std::string& a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argv.size()) throw Usage("option '" + a + "' expects a value");
        return argv[++i];
      };
      if (a == "--model") model = value();
      else if (a == "--log") logs.push_back(value());
      else if (a == "--map") map_file = value();
      else if (a == "--free") free = split(value(), ','), free_given = true;
      else if (a == "--validate") validate.push_back(value());
      else if (a == "--set") sets = split(value(), ',');
      else if (a == "--segment") segment = std::stod(value()), segment_given = true;
      else if (a == "--max-iterations") max_iterations = std::stoi(value());
      else if (a == "--equation-error") equation_only = true;
      else if (a == "--json") json = true;
      else if (a == "--progress") progress = true;
      else if (a == "--quiet") quiet = true;
      else if (a == "--robust") huber = 3, robust_given = true;
      else if (a == "--huber") {
        const std::string v = value();
        char* end = nullptr;
        huber = std::strtod(v.c_str(), &end);
        robust_given = true;
        if (v.empty() || *end != '\0' || !(huber > 0) || !std::isfinite(huber))
          throw Usage("--huber expects a positive threshold in noise sigmas, got '" + v + "'");
      } else if (a == "--plot") plot = value();
      else if (a == "--save-predictions") save_dir = value();
      else if (a == "--inputs-from") {
        const std::string v = value();
        char* end = nullptr;
        inputs_from = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !(inputs_from >= 0) || !std::isfinite(inputs_from))
          throw Usage("--inputs-from expects a non-negative time in seconds, got '" + v + "'");
      }
      else if (a == "--help" || a == "-h") return std::cout << kFitUsage, 0;
      else throw Usage("unknown option '" + a + "'");
    }
    if (model.empty()) throw Usage("fit expects --model M");
    if (logs.empty()) throw Usage("fit expects at least one --log F.csv");
    if (progress && quiet) throw Usage("--progress and --quiet exclude each other");
    if (!save_dir.empty() && !std::filesystem::is_directory(save_dir))
      throw Usage("--save-predictions: '" + save_dir + "' is not an existing folder");
    if (!plot.empty()) {
      try {
        omnisim::check_plot_path(plot);
      } catch (const omnisim::BadInput& e) {
        throw Usage(e.what());
      }
    }
    // A compiled-in model or a spec path (derived, compiled and cached), in quasi-velocities: the regressor and
    // the equations fit.hpp identifies with are those of Borisov Eq. 2.3.
    const omnigen::AnyModel* m = &omnisim::model_named(model, "quasi");
    if (!m->regressor || !m->jac_p || m->surface != "plane")
      throw Usage("model '" + model + "' has no inertial-parameter regressor: fit takes a vehicle on the plane");
    // The mapping's recommended fit (its `fit:` block) for each option the command line does not give.
    omnigen::LogMapping mapping;
    const bool mapped = !map_file.empty();
    if (mapped) mapping = omnigen::read_mapping(map_file, *m);
    const omnigen::LogMapping::FitDefaults& fd = mapping.fit;
    if (!free_given && fd.has_free) free = fd.free.empty() ? std::vector<std::string>{"none"} : fd.free;
    if (free.empty()) throw Usage("fit expects --free p1,p2,... (the parameters to estimate) or --free none (or a mapping whose fit: block has free)");
    const bool no_fit = free.size() == 1 && free[0] == "none";
    if (no_fit) free.clear();
    if (!robust_given && fd.has_robust) huber = fd.robust ? 3 : 0;
    if (!segment_given && fd.has_segment) segment = fd.segment;
    std::vector<double> reference = m->default_params;
    for (const auto& [name, v] : fd.set) reference[static_cast<size_t>(m->param(name))] = v;
    for (const auto& kv : sets) {
      const auto eq = kv.find('=');
      const int k = eq == std::string::npos ? -1 : m->param(kv.substr(0, eq));
      if (k < 0) throw Usage("--set: expected name=value with a parameter of " + m->name + ", got '" + kv + "'");
      reference[static_cast<size_t>(k)] = std::stod(kv.substr(eq + 1));
    }
    for (const auto& f : free)
      if (m->param(f) < 0) {
        std::string p;
        for (const auto& n : m->param_names) p += (p.empty() ? "" : ", ") + n;
        throw Usage("--free: unknown parameter '" + f + "' (parameters of " + m->name + ": " + p + ")");
      }
    std::vector<omnigen::FitLog> data;
    for (const auto& f : logs) data.push_back(omnigen::read_fit_log(f, *m, mapped ? &mapping : nullptr));
    std::vector<omnigen::FitLog> held;
    for (const auto& f : validate) held.push_back(omnigen::read_fit_log(f, *m, mapped ? &mapping : nullptr));

    omnigen::OutputErrorOptions opt;
    opt.segment_seconds = segment;
    opt.progress = progress;
    opt.progress_after = quiet ? -1 : 2.0;
    opt.max_iterations = equation_only ? 0 : max_iterations;
    opt.huber = huber;
    omnigen::FitReport r;
    if (no_fit) {
      // Nothing fitted: the given parameters, each fitted log's segment-restart residuals as the fit would see them.
      r.params = reference;
      r.converged = true;
      r.message = "nothing fitted (--free none)";
      std::map<std::string, std::pair<double, int>> acc;
      for (const auto& log : data) {
        const omnigen::Prediction p = omnigen::predict_log(*m, log, reference, opt);
        r.traces.push_back(p.trace);
        for (const auto& [n, f] : omnigen::trace_fit(p.trace, log)) acc[n].first += f.rms * f.rms * f.samples, acc[n].second += f.samples;
      }
      for (const auto& [n, a] : acc) r.residual_rms[n] = std::sqrt(a.first / std::max(1, a.second));
    } else {
      r = omnigen::fit_parameters(*m, data, free, reference, opt);
      if (equation_only) r.converged = true, r.message = "equation error only (--equation-error): the regressor's least squares, no output error";
    }
    std::vector<omnigen::OpenLoop> open;
    std::vector<omnigen::Prediction> restart;
    std::vector<omnigen::FitTrace> open_traces;
    for (const auto& log : held) {
      open.push_back(omnigen::open_loop(*m, log, r.params, opt));
      open_traces.push_back(open.back().trace);
      restart.push_back(omnigen::predict_log(*m, log, r.params, opt));
    }
    // Predicted inputs of every log (fitted and held out), at the estimate.
    std::vector<omnigen::InputPrediction> fit_inputs, held_inputs;
    std::vector<const omnigen::FitTrace*> held_input_traces;
    for (const auto& log : data) fit_inputs.push_back(omnigen::predict_inputs(*m, log, r.params, inputs_from));
    for (const auto& log : held) held_inputs.push_back(omnigen::predict_inputs(*m, log, r.params, inputs_from));
    for (const auto& p : held_inputs) held_input_traces.push_back(&p.trace);

    const std::string inputs_when = " (inverse dynamics along the smoothed logged motion" +
                                    (inputs_from > 0 ? ", t >= " + num(inputs_from) + " s" : std::string()) + ")";
    std::ostringstream o;
    if (json) {  // nlohmann::json escapes every string; a file name that is not UTF-8 gets U+FFFD (replace)
      Json j;
      j["model"] = m->name;
      j["estimates"] = Json::object();
      j["std_errors"] = Json::object();
      for (size_t k = 0; k < free.size(); ++k) j["estimates"][free[k]] = rounded(r.estimate[k]), j["std_errors"][free[k]] = rounded(r.std_error[k]);
      j["base_parameters"] = Json::array();
      for (const auto& b : r.base)
        j["base_parameters"].push_back({{"formula", b.formula}, {"value", rounded(b.value)}, {"std_error", rounded(b.std_error)}});
      j["unidentifiable"] = r.unidentifiable;
      j["correlated"] = Json::array();
      for (const auto& [a, b] : r.correlated) j["correlated"].push_back(Json::array({a, b}));
      j["residual_rms"] = Json::object();
      for (const auto& [n, v] : r.residual_rms) j["residual_rms"][n] = rounded(v);
      if (huber > 0) j["outliers"] = {{"huber", rounded(huber)}, {"residuals", r.outliers}, {"equation_rows", r.equation_outliers}};
      j["fit"] = Json::array();
      for (size_t L = 0; L < data.size(); ++L)
        j["fit"].push_back({{"file", logs[L]}, {"signals", fit_json(omnigen::trace_fit(r.traces[L], data[L]), true)},
                            {"inputs", input_json(fit_inputs[L])}, {"dropped_rows", data[L].dropped_rows},
                            {"missing_samples", missing_json(data[L])}});
      j["validation"] = Json::array();
      for (size_t L = 0; L < held.size(); ++L) {
        Json v = {{"file", validate[L]}, {"signals", fit_json(open[L].signals, true)}, {"inputs", input_json(held_inputs[L])}, {"diverged", open[L].diverged},
                  {"dropped_rows", held[L].dropped_rows}, {"missing_samples", missing_json(held[L])}, {"segment_restart", Json::object()}};
        for (const auto& [n, x] : restart[L].rms) v["segment_restart"][n] = {{"rms", rounded(x)}};
        j["validation"].push_back(v);
      }
      const omnigen::SignalFit pooled_inputs = omnigen::pooled_signal_fit(held_input_traces);
      if (!held.empty()) j["validation_inputs_pooled"] = {{"rms", rounded(pooled_inputs.rms)}, {"r2", rounded(pooled_inputs.r2)}, {"samples", pooled_inputs.samples}};
      j["inputs_from"] = rounded(inputs_from);
      j["iterations"] = r.iterations;
      j["converged"] = r.converged;
      j["message"] = r.message;
      o << j.dump(-1, ' ', false, Json::error_handler_t::replace) << "\n";
    } else {
      o << "fit of " << m->name << " to " << logs.size() << " log(s): " << (r.converged ? "converged" : "NOT converged")
        << " after " << r.iterations << " iterations (" << r.message << ")\n";
      for (size_t q = 0; q < free.size(); ++q) {
        // A parameter the data cannot separate is not estimated: say so rather than print "+- 0".
        const bool held_here = std::find(r.unidentifiable.begin(), r.unidentifiable.end(), free[q]) != r.unidentifiable.end();
        o << "  " << free[q] << " = " << num(r.estimate[q])
          << (held_here ? std::string(" (held at its reference value: not separately identifiable)") : " +- " + num(r.std_error[q])) << "\n";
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
      o << "residual RMS (the fit's own, segment restart: each " << num(segment) << " s segment from a fitted state):";
      for (const auto& [n, v] : r.residual_rms) o << " " << n << " " << num(v);
      o << "\n";
      for (size_t L = 0; L < data.size(); ++L) {
        o << "fit log " << logs[L] << dirty_text(data[L]) << ", segment restart:\n" << text_fit(omnigen::trace_fit(r.traces[L], data[L]));
        o << "  predicted inputs" << inputs_when << ":\n" << text_inputs(fit_inputs[L]);
      }
      for (size_t L = 0; L < held.size(); ++L) {
        o << "validation " << validate[L] << dirty_text(held[L]) << ", open loop from the first sample" << (open[L].diverged ? " (DIVERGED)" : "")
          << ":\n" << text_fit(open[L].signals);
        o << "  segment restart RMS (not a prediction):";
        for (const auto& [n, v] : restart[L].rms) o << " " << n << " " << num(v);
        o << "\n";
        o << "  predicted inputs" << inputs_when << ":\n" << text_inputs(held_inputs[L]);
      }
      if (!held.empty()) {
        const omnigen::SignalFit p = omnigen::pooled_signal_fit(held_input_traces);
        o << "validation, predicted inputs" << inputs_when << ", pooled over " << held.size() << " log(s) and every input: RMS "
          << num(p.rms) << ", R^2 " << num(p.r2) << " (" << p.samples << " samples)\n";
      }
      if (held.size() > 1) o << "validation, open loop, pooled over " << held.size() << " logs:\n" << text_fit(pooled_fit(open_traces, held));
    }
    std::cout << (json ? o.str() : for_terminal(o.str())) << std::flush;
    if (!save_dir.empty()) {
      for (size_t L = 0; L < data.size(); ++L) save_predictions(save_dir, data[L], r.traces[L], fit_inputs[L]);
      for (size_t L = 0; L < held.size(); ++L) save_predictions(save_dir, held[L], open[L].trace, held_inputs[L]);
    }
    if (!plot.empty()) {
      std::vector<omnigen::FitTrace> traces = r.traces;
      traces.insert(traces.end(), open_traces.begin(), open_traces.end());
      std::vector<const omnigen::FitLog*> logs_of;
      for (const auto& d : data) logs_of.push_back(&d);
      for (const auto& h : held) logs_of.push_back(&h);
      plot_traces(traces, logs_of, logs.size(), plot, std::string("omnisim fit: ").append(m->name).append(" (logged vs predicted)"));
    }
    // What to look at (omnigen/fit_hints.hpp): after a fit that did not converge everything, after one that did
    // only a specific cause (a unit, a sign), which the parameters would otherwise absorb silently.
    const omnigen::FitHints hints = omnigen::fit_hints(*m, data, reference, opt);
    const bool hint = !r.converged || !hints.causes.empty();
    if (!r.converged) std::cerr << "omnisim fit: error: the fit did not converge: " << for_terminal(r.message) << "\n";
    if (hint && !hints.summary.empty()) std::cerr << "omnisim fit: hint: " << for_terminal(hints.summary) << "\n";
    for (const auto& h : hints.causes) std::cerr << "omnisim fit: hint: " << for_terminal(h) << "\n";
    for (const auto& h : hints.general)
      if (!r.converged) std::cerr << "omnisim fit: hint: " << for_terminal(h) << "\n";
    if (!r.converged) return 1;
    return 0;
  } catch (const Usage& e) {
    std::cerr << "omnisim fit: error: " << for_terminal(e.what()) << "\n" << kFitUsage;
    return 2;
  } catch (const omnisim::BadInput& e) {  // a bad spec path: omnigen's file:line:column message
    std::cerr << "omnisim fit: " << for_terminal(e.what()) << "\n";
    return 2;
  } catch (const omnigen::CsvError& e) {
    std::cerr << for_terminal(e.what()) << "\n";
    return 2;
  } catch (const omnigen::LogError& e) {
    std::cerr << for_terminal(e.what()) << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "omnisim fit: error: " << for_terminal(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "omnisim fit: internal error: " << for_terminal(e.what()) << "\n";
    return 1;
  }
}
