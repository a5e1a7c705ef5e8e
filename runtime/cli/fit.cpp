// omnisim fit --model M|SPEC.yaml --log F.csv [--log ...] [--map F.yaml] --free p1,p2,...|none [--validate F.csv ...] [--json]
//             [--set k=v,...] [--segment S] [--robust | --huber K] [--plot F.png|svg] [--progress | --quiet]
// The command line of identification: parse the flags, read the logs and call the library omnigen::fit
// (omnigen/fit_report.hpp: equation error then output error), print its report as text or JSON
// (docs/conventions.md section 7). Bad input: exit status 2 with file:line:column; a fit that does not converge: the
// report says so with Ceres' message and the exit status is 1.
#include "fit.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "omnigen/atomic_file.hpp"
#include "omnigen/fit_hints.hpp"
#include "omnigen/fit_log_io.hpp"
#include "omnigen/fit_report.hpp"

#include "models.hpp"
#include "options.hpp"
#include "plot.hpp"
#include "safe_text.hpp"

namespace {

using omnigen::UserError;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

using omnigen::safe_text::for_terminal;

// The command line as given.
struct FitFlags {
  std::string model, map_file, plot, save_dir;
  double inputs_from = 0;
  std::vector<std::string> logs, free, sets, validate;
  bool json = false, progress = false, quiet = false, free_given = false, robust_given = false, segment_given = false;
  double segment = 2.0, huber = 0;
  int max_iterations = 100;
  bool equation_only = false;  // --equation-error: the least-squares fit on the regressor only (no output error)
};

// A number >= 0 (or > 0) that is finite, for --huber and --inputs-from.
double number_flag(const std::string& v, bool positive, const std::string& error) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !(positive ? x > 0 : x >= 0) || !std::isfinite(x)) throw UserError(error + ", got '" + v + "'");
  return x;
}

// A whole number >= 1, for --max-iterations.
int count_flag(const std::string& v, const std::string& error) {
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || n < 1 || n > 1000000) throw UserError(error + ", got '" + v + "'");
  return static_cast<int>(n);
}

// The flags of `omnisim fit`, declared into `f` (the values are checked as they are read).
void declare_flags(CLI::App* c, FitFlags& f) {
  c->add_option("--model", f.model, "a compiled-in model (omnisim list) or the path of a spec (derived, compiled and\n"
                                    "cached on first use)")->option_text("M");
  c->add_option("--log", f.logs, "a logged run to fit (repeatable)")->option_text("F.csv")->allow_extra_args(false);
  c->add_option("--map", f.map_file, "renames columns and converts units (docs/fit.md); its fit: {free, set, robust,\n"
                                     "segment} block is the recommended fit, used for each option not given")->option_text("F.yaml");
  c->add_option_function<std::string>("--free", [&f](const std::string& v) { f.free = split(v, ','), f.free_given = true; },
                                      "the parameters to estimate; none: evaluate and validate the parameters as given")
      ->option_text("p1,p2,...|none");
  c->add_option("--validate", f.validate, "a held-out log (repeatable), simulated open loop from its first sample under its\n"
                                          "logged inputs: RMS, NRMSE fit, R^2 per signal; the segment-restart RMS besides")
      ->option_text("F.csv")->allow_extra_args(false);
  c->add_option_function<std::string>("--set", [&f](const std::string& v) { f.sets = split(v, ','); },
                                      "reference parameter values (after the mapping's set, entry by entry)")->option_text("k=v,...");
  c->add_option_function<std::string>("--segment", [&f](const std::string& v) {
    f.segment = number_flag(v, true, "--segment expects a positive length in seconds"), f.segment_given = true;
  }, "the length of the output error's shooting segments (default 2)")->option_text("SECONDS");
  c->add_option_function<std::string>("--max-iterations", [&f](const std::string& v) {
    f.max_iterations = count_flag(v, "--max-iterations expects a whole number from 1 to 1000000");
  }, "Ceres' iterations at most (default 100)")->option_text("N");
  CLI::Option* robust = c->add_flag_callback("--robust", [&f] { f.huber = 3, f.robust_given = true; },
                                             "reject outliers: Huber loss beyond 3 noise sigmas; equation-error rows beyond\n"
                                             "4 RMS dropped");
  c->add_option_function<std::string>("--huber", [&f](const std::string& v) {
    f.huber = number_flag(v, true, "--huber expects a positive threshold in noise sigmas"), f.robust_given = true;
  }, "--robust with another threshold K, in noise sigmas")->option_text("K")->excludes(robust);
  c->add_option("--plot", f.plot, "draw logged versus predicted signals for every log")->option_text("F.png|F.svg");
  c->add_flag("--progress", f.progress, "a line per iteration on stderr from the start (default: once the fit runs\n"
                                        "longer than 2 s)");
  c->add_flag("--quiet", f.quiet, "no progress lines");
  c->add_flag("--json", f.json, "the report as one JSON object (docs/conventions.md section 7)");
  c->add_option_function<std::string>("--inputs-from", [&f](const std::string& v) {
    f.inputs_from = number_flag(v, false, "--inputs-from expects a non-negative time in seconds");
  }, "predicted inputs from this many seconds after each log's start (default 0)")->option_text("SECONDS");
  c->add_option("--save-predictions", f.save_dir, "write DIR/<log stem>.csv per log: t, each signal and <signal>_pred (open\n"
                                                  "loop for --validate logs), each input and <input>_pred")->option_text("DIR");
  c->add_flag("--equation-error", f.equation_only, "stop after the equation error (least squares of the inputs' equations on\n"
                                                   "the regressor)");
}

// The flags each on their own, before anything is read.
void check_flags(const FitFlags& f) {
  if (f.model.empty()) throw UserError("fit expects --model M");
  if (f.logs.empty()) throw UserError("fit expects at least one --log F.csv");
  if (f.progress && f.quiet) throw UserError("--progress and --quiet exclude each other");
  if (!f.save_dir.empty() && !std::filesystem::is_directory(f.save_dir))
    throw UserError("--save-predictions: '" + f.save_dir + "' is not an existing folder");
  if (!f.plot.empty()) omnisim::check_plot_path(f.plot);
}

// A compiled-in model or a spec path (derived, compiled and cached), in quasi-velocities: the regressor and the
// equations the library identifies with are those of Borisov Eq. 2.3.
const omnigen::AnyModel& fit_model(const std::string& name) {
  const omnigen::AnyModel& m = omnisim::model_named(name, "quasi");
  if (!m.regressor || !m.jac_p || m.surface != "plane")
    throw UserError("model '" + name + "' has no inertial-parameter regressor: fit takes a vehicle on the plane");
  return m;
}

// The request: the mapping's recommended fit (its `fit:` block) for each option the command line does not give,
// the reference parameters (defaults, the mapping's set, then --set), and the logs read through the mapping.
omnigen::FitRequest request_of(FitFlags& f, const omnigen::AnyModel& m) {
  omnigen::LogMapping mapping;
  const bool mapped = !f.map_file.empty();
  if (mapped) mapping = omnigen::read_mapping(f.map_file, m);
  const omnigen::LogMapping::FitDefaults& fd = mapping.fit;
  if (!f.free_given && fd.has_free) f.free = fd.free.empty() ? std::vector<std::string>{"none"} : fd.free;
  if (f.free.empty()) throw UserError("fit expects --free p1,p2,... (the parameters to estimate) or --free none (or a mapping whose fit: block has free)");
  if (f.free.size() == 1 && f.free[0] == "none") f.free.clear();
  if (!f.robust_given && fd.has_robust) f.huber = fd.robust ? 3 : 0;
  if (!f.segment_given && fd.has_segment) f.segment = fd.segment;
  omnigen::FitRequest rq;
  rq.reference = m.default_params;
  for (const auto& [name, v] : fd.set) rq.reference[static_cast<size_t>(m.param(name))] = v;
  for (const auto& kv : f.sets) {
    const auto eq = kv.find('=');
    const int k = eq == std::string::npos ? -1 : m.param(kv.substr(0, eq));
    if (k < 0) throw UserError("--set: expected name=value with a parameter of " + m.name + ", got '" + kv + "'");
    rq.reference[static_cast<size_t>(k)] = std::stod(kv.substr(eq + 1));
  }
  for (const auto& name : f.free)
    if (m.param(name) < 0) {
      std::string p;
      for (const auto& n : m.param_names) p += (p.empty() ? "" : ", ") + n;
      throw UserError("--free: unknown parameter '" + name + "' (parameters of " + m.name + ": " + p + ")");
    }
  rq.free = f.free;
  for (const auto& file : f.logs) rq.logs.push_back(omnigen::read_fit_log(file, m, mapped ? &mapping : nullptr));
  for (const auto& file : f.validate) rq.validation.push_back(omnigen::read_fit_log(file, m, mapped ? &mapping : nullptr));
  rq.options.segment_seconds = f.segment;
  rq.options.progress = f.progress;
  rq.options.progress_after = f.quiet ? -1 : 2.0;
  rq.options.max_iterations = f.max_iterations;
  rq.options.huber = f.huber;
  rq.inputs_from = f.inputs_from;
  rq.equation_error_only = f.equation_only;
  return rq;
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


// The files --save-predictions and --plot ask for.
void write_outputs(const FitFlags& f, const omnigen::FitRequest& rq, const omnigen::FitReport& rep) {
  if (!f.save_dir.empty()) {
    for (size_t L = 0; L < rq.logs.size(); ++L) save_predictions(f.save_dir, rq.logs[L], rep.fitted[L].trace, rep.fitted[L].inputs);
    for (size_t L = 0; L < rq.validation.size(); ++L) save_predictions(f.save_dir, rq.validation[L], rep.validation[L].trace, rep.validation[L].inputs);
  }
  if (!f.plot.empty()) {
    std::vector<omnigen::FitTrace> traces;
    std::vector<const omnigen::FitLog*> logs_of;
    for (size_t L = 0; L < rq.logs.size(); ++L) traces.push_back(rep.fitted[L].trace), logs_of.push_back(&rq.logs[L]);
    for (size_t L = 0; L < rq.validation.size(); ++L) traces.push_back(rep.validation[L].trace), logs_of.push_back(&rq.validation[L]);
    plot_traces(traces, logs_of, rq.logs.size(), f.plot, std::string("omnisim fit: ").append(rep.model).append(" (logged vs predicted)"));
  }
}

// What to look at (omnigen/fit_hints.hpp): after a fit that did not converge everything, after one that did only a
// specific cause (a unit, a sign), which the parameters would otherwise absorb silently. Returns the exit status.
int report_hints(const omnigen::AnyModel& m, const omnigen::FitRequest& rq, const omnigen::FitResult& r) {
  const omnigen::FitHints hints = omnigen::fit_hints(m, rq.logs, rq.reference, rq.options);
  const bool hint = !r.converged || !hints.causes.empty();
  if (!r.converged) std::cerr << "omnisim fit: error: the fit did not converge: " << for_terminal(r.message) << "\n";
  if (hint && !hints.summary.empty()) std::cerr << "omnisim fit: hint: " << for_terminal(hints.summary) << "\n";
  for (const auto& h : hints.causes) std::cerr << "omnisim fit: hint: " << for_terminal(h) << "\n";
  for (const auto& h : hints.general)
    if (!r.converged) std::cerr << "omnisim fit: hint: " << for_terminal(h) << "\n";
  return r.converged ? 0 : 1;
}

}  // namespace

namespace {

// Runs the parsed command: flags checked, logs read, the fit, its report and outputs. Returns the exit status.
int run_fit(FitFlags& f) {
  try {
    check_flags(f);
    const omnigen::AnyModel& m = fit_model(f.model);
    const omnigen::FitRequest request = request_of(f, m);
    const omnigen::FitReport report = omnigen::identify(m, request);
    std::cout << (f.json ? report.json() : for_terminal(report.text())) << std::flush;
    write_outputs(f, request, report);
    return report_hints(m, request, report.result);
  } catch (const UserError& e) {  // the flags, a spec path, a log, a mapping: file:line:column when in a file
    std::cerr << for_terminal(e.report("omnisim fit")) << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "omnisim fit: error: " << for_terminal(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "omnisim fit: internal error: " << for_terminal(e.what()) << "\n";
    return 1;
  }
}

}  // namespace

omnigen::command_line::Command add_fit_command(CLI::App& root, omnigen::command_line::Help& help) {
  CLI::App* c = omnigen::command_line::command(
      root, help, "fit", "fit parameters (masses, inertias, friction, motor constants) to logged runs",
      "omnisim fit --model M --log F.csv [--log F2.csv ...] [--map F.yaml] --free p1,p2,...|none\n"
      "                   [--validate F.csv ...] [--set k=v,...] [--segment SECONDS] [--max-iterations N]\n"
      "                   [--robust | --huber K] [--plot F.png|F.svg] [--progress | --quiet] [--json]\n"
      "                   [--inputs-from SECONDS] [--save-predictions DIR] [--equation-error]",
      "Fits the free parameters to logged runs: equation error on the regressor for a start, then output error\n"
      "with Ceres (multiple shooting); standard errors, base parameters, --validate on held-out logs.\n"
      "Predicted inputs: per log, the inputs the fitted model needs for the smoothed logged motion (inverse\n"
      "dynamics through friction and actuators) against the logged ones (RMS, R^2).\n"
      "Exit status: 0, 1 when the fit does not converge (the report says so with Ceres' message), 2 bad input.");
  auto flags = std::make_shared<FitFlags>();
  declare_flags(c, *flags);
  return {c, [flags] { return run_fit(*flags); }};
}
