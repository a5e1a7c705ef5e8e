// omnisim fit --model M|SPEC.yaml --log F.csv [--log ...] [--map F.yaml] --free p1,p2,... [--validate F.csv] [--json]
//             [--set k=v,...] [--segment S] [--robust | --huber K] [--plot F.png|svg] [--progress | --quiet]
// Equation-error then output-error identification (runtime/omnigen/fit.hpp); prints the report as text or JSON
// (DESIGN.md section 5). Bad input: exit status 2 with file:line:column; a fit that does not converge: the
// report says so with Ceres' message and the exit status is 1.
#include "fit.hpp"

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

#include "omnigen/fit.hpp"
#include "omnigen/fit_log_io.hpp"
#include "models.hpp"
#include "options.hpp"
#include "plot.hpp"

namespace {

const char* kFitUsage =
    "usage: omnisim fit --model M --log F.csv [--log F2.csv ...] [--map F.yaml] --free p1,p2,...\n"
    "                   [--validate F.csv] [--set k=v,...] [--segment SECONDS] [--max-iterations N]\n"
    "                   [--robust | --huber K] [--plot F.png|F.svg] [--progress | --quiet] [--json]\n"
    "  M: a compiled-in model (omnisim list) or the path of a spec (derived, compiled and cached on first use).\n"
    "  Fits the free parameters (masses, inertias, friction, motor constants) to logged runs: equation error on\n"
    "  the regressor for a start, then output error with Ceres (multiple shooting). --map renames columns and\n"
    "  converts units (see docs/fit.md); --validate reports the prediction error on a held-out log.\n"
    "  --robust rejects outliers (Huber loss beyond 3 noise sigmas, --huber K for another threshold; equation-\n"
    "  error rows beyond 4 RMS dropped). --plot draws logged versus predicted signals for every log.\n"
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

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (c == '\n') o += "\\n";
    else o += c;
  }
  return o + "\"";
}

std::string num(double v, int digits = 10) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// JSON is read by programs: every number with 17 significant digits (it reads back as the same double).
std::string jnum(double v) { return num(v, 17); }

// Writes each trace as t, then logged and predicted per signal, into a scratch folder and draws them.
void plot_traces(const std::vector<omnigen::FitTrace>& traces, size_t n_training, const std::string& out, const std::string& title) {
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
      for (size_t g = 0; g < tr.signals.size(); ++g) f << "," << tr.logged[g][j] << "," << tr.predicted[g][j];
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
    std::string model, map_file, validate, plot;
    std::vector<std::string> logs, free, sets;
    bool json = false, progress = false, quiet = false;
    double segment = 2.0, huber = 0;
    int max_iterations = 100;
    for (size_t i = 0; i < argv.size(); ++i) {
      const std::string& a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argv.size()) throw Usage("option '" + a + "' expects a value");
        return argv[++i];
      };
      if (a == "--model") model = value();
      else if (a == "--log") logs.push_back(value());
      else if (a == "--map") map_file = value();
      else if (a == "--free") free = split(value(), ',');
      else if (a == "--validate") validate = value();
      else if (a == "--set") sets = split(value(), ',');
      else if (a == "--segment") segment = std::stod(value());
      else if (a == "--max-iterations") max_iterations = std::stoi(value());
      else if (a == "--json") json = true;
      else if (a == "--progress") progress = true;
      else if (a == "--quiet") quiet = true;
      else if (a == "--robust") huber = 3;
      else if (a == "--huber") {
        const std::string v = value();
        char* end = nullptr;
        huber = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !(huber > 0) || !std::isfinite(huber))
          throw Usage("--huber expects a positive threshold in noise sigmas, got '" + v + "'");
      } else if (a == "--plot") plot = value();
      else if (a == "--help" || a == "-h") return std::cout << kFitUsage, 0;
      else throw Usage("unknown option '" + a + "'");
    }
    if (model.empty()) throw Usage("fit expects --model M");
    if (logs.empty()) throw Usage("fit expects at least one --log F.csv");
    if (free.empty()) throw Usage("fit expects --free p1,p2,... (the parameters to estimate)");
    if (progress && quiet) throw Usage("--progress and --quiet exclude each other");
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
    std::vector<double> reference = m->default_params;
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
    omnigen::LogMapping mapping;
    const bool mapped = !map_file.empty();
    if (mapped) mapping = omnigen::read_mapping(map_file, *m);
    std::vector<omnigen::FitLog> data;
    for (const auto& f : logs) data.push_back(omnigen::read_fit_log(f, *m, mapped ? &mapping : nullptr));
    std::vector<omnigen::FitLog> held;
    if (!validate.empty()) held.push_back(omnigen::read_fit_log(validate, *m, mapped ? &mapping : nullptr));

    omnigen::OutputErrorOptions opt;
    opt.segment_seconds = segment;
    opt.progress = progress;
    opt.progress_after = quiet ? -1 : 2.0;
    opt.max_iterations = max_iterations;
    opt.huber = huber;
    const omnigen::FitReport r = omnigen::fit_parameters(*m, data, free, reference, opt);
    std::map<std::string, double> prediction;
    omnigen::Prediction validation;
    if (!held.empty()) prediction = (validation = omnigen::predict_log(*m, held[0], r.params, opt)).rms;

    std::ostringstream o;
    if (json) {
      o << "{\"model\": " << json_string(m->name) << ", \"estimates\": {";
      for (size_t k = 0; k < free.size(); ++k) o << (k ? ", " : "") << json_string(free[k]) << ": " << jnum(r.estimate[k]);
      o << "}, \"std_errors\": {";
      for (size_t k = 0; k < free.size(); ++k) o << (k ? ", " : "") << json_string(free[k]) << ": " << jnum(r.std_error[k]);
      o << "}, \"base_parameters\": [";
      for (size_t k = 0; k < r.base.size(); ++k)
        o << (k ? ", " : "") << "{\"formula\": " << json_string(r.base[k].formula) << ", \"value\": " << jnum(r.base[k].value)
          << ", \"std_error\": " << jnum(r.base[k].std_error) << "}";
      o << "], \"unidentifiable\": [";
      for (size_t k = 0; k < r.unidentifiable.size(); ++k) o << (k ? ", " : "") << json_string(r.unidentifiable[k]);
      o << "], \"correlated\": [";
      for (size_t k = 0; k < r.correlated.size(); ++k)
        o << (k ? ", " : "") << "[" << json_string(r.correlated[k].first) << ", " << json_string(r.correlated[k].second) << "]";
      o << "], \"residual_rms\": {";
      size_t k = 0;
      for (const auto& [n, v] : r.residual_rms) o << (k++ ? ", " : "") << json_string(n) << ": " << jnum(v);
      o << "}";
      if (huber > 0) o << ", \"outliers\": {\"huber\": " << jnum(huber) << ", \"residuals\": " << r.outliers << ", \"equation_rows\": " << r.equation_outliers << "}";
      if (!held.empty()) {
        o << ", \"validation\": {\"file\": " << json_string(validate) << ", \"residual_rms\": {";
        k = 0;
        for (const auto& [n, v] : prediction) o << (k++ ? ", " : "") << json_string(n) << ": " << jnum(v);
        o << "}}";
      }
      o << ", \"iterations\": " << r.iterations << ", \"converged\": " << (r.converged ? "true" : "false")
        << ", \"message\": " << json_string(r.message) << "}\n";
    } else {
      o << "fit of " << m->name << " to " << logs.size() << " log(s): " << (r.converged ? "converged" : "NOT converged")
        << " after " << r.iterations << " iterations (" << r.message << ")\n";
      for (size_t q = 0; q < free.size(); ++q) o << "  " << free[q] << " = " << num(r.estimate[q]) << " +- " << num(r.std_error[q]) << "\n";
      o << "base parameters (what the data determines):\n";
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
      o << "residual RMS:";
      for (const auto& [n, v] : r.residual_rms) o << " " << n << " " << num(v);
      o << "\n";
      if (!held.empty()) {
        o << "prediction RMS on " << validate << ":";
        for (const auto& [n, v] : prediction) o << " " << n << " " << num(v);
        o << "\n";
      }
    }
    std::cout << o.str() << std::flush;
    if (!plot.empty()) {
      std::vector<omnigen::FitTrace> traces = r.traces;
      if (!held.empty()) traces.push_back(validation.trace);
      plot_traces(traces, logs.size(), plot, std::string("omnisim fit: ").append(m->name).append(" (logged vs predicted)"));
    }
    if (!r.converged) {
      std::cerr << "omnisim fit: error: the fit did not converge: " << r.message << "\n";
      return 1;
    }
    return 0;
  } catch (const Usage& e) {
    std::cerr << "omnisim fit: error: " << e.what() << "\n" << kFitUsage;
    return 2;
  } catch (const omnisim::BadInput& e) {
    std::cerr << "omnisim fit: " << e.what() << "\n";
    return 2;
  } catch (const omnigen::CsvError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const omnigen::LogError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "omnisim fit: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "omnisim fit: internal error: " << e.what() << "\n";
    return 1;
  }
}
