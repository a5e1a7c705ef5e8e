// Traces of logged against predicted signals and their figures (RMS, NRMSE fit, R^2), per log and pooled.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "internal.hpp"
#include "omnigen/fit.hpp"

namespace omnigen {

void unwrap_heading(FitTrace& tr, const FitLog* log) {
  for (size_t g = 0; g < tr.signals.size(); ++g) {
    if (tr.signals[g] != "phi") continue;
    auto& lg = tr.logged[g];
    auto& pr = tr.predicted[g];
    long last = -1;
    for (size_t j = 0; j < lg.size(); ++j) {
      if (log && j < tr.rows.size() && log->is_missing("phi", static_cast<size_t>(tr.rows[j]))) continue;
      const double e = std::remainder(pr[j] - lg[j], 2 * M_PI);
      if (last >= 0) lg[j] = lg[static_cast<size_t>(last)] + std::remainder(lg[j] - lg[static_cast<size_t>(last)], 2 * M_PI);
      pr[j] = lg[j] + e;
      last = static_cast<long>(j);
    }
  }
}

std::map<std::string, SignalFit> trace_fit(const FitTrace& tr, const FitLog& log) {
  std::map<std::string, SignalFit> out;
  for (size_t g = 0; g < tr.signals.size(); ++g) {
    double sum = 0, see = 0, syy = 0;
    int n = 0;
    auto valid = [&](size_t j) { return j >= tr.rows.size() || !log.is_missing(tr.signals[g], static_cast<size_t>(tr.rows[j])); };
    for (size_t j = 0; j < tr.t.size(); ++j)
      if (valid(j)) sum += tr.logged[g][j], ++n;
    const double mean = sum / std::max(1, n);
    for (size_t j = 0; j < tr.t.size(); ++j)
      if (valid(j)) see += std::pow(tr.logged[g][j] - tr.predicted[g][j], 2), syy += std::pow(tr.logged[g][j] - mean, 2);
    SignalFit f;
    f.samples = n;
    f.rms = std::sqrt(see / std::max(1, n));
    f.nrmse_fit = syy > 0 ? 100 * (1 - std::sqrt(see / syy)) : std::nan("");
    f.r2 = syy > 0 ? 1 - see / syy : std::nan("");
    out[tr.signals[g]] = f;
  }
  return out;
}

std::map<std::string, SignalFit> pooled_fit(const std::vector<FitTrace>& traces, const std::vector<FitLog>& logs) {
  FitTrace all;
  std::map<std::string, size_t> index;
  FitLog none;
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
  std::map<std::string, SignalFit> out;
  for (size_t g = 0; g < all.signals.size(); ++g) {
    FitTrace one;
    one.signals = {all.signals[g]};
    one.logged = {all.logged[g]};
    one.predicted = {all.predicted[g]};
    one.t.assign(all.logged[g].size(), 0.0);
    out[all.signals[g]] = trace_fit(one, none).at(all.signals[g]);
  }
  return out;
}

namespace fit_detail {

FitTrace empty_trace(const std::string& file, const std::vector<Measured>& signals) {
  FitTrace tr;
  tr.file = file;
  for (const auto& ms : signals) tr.signals.push_back(ms.name);
  tr.logged.resize(signals.size());
  tr.predicted.resize(signals.size());
  return tr;
}

void append_samples(FitTrace& tr, const FitLog& log, const std::vector<Measured>& signals, const std::vector<int>& samples,
                    const std::vector<double>& residuals) {
  const size_t ns = signals.size();
  for (size_t q = 0; q < samples.size(); ++q) {
    const size_t j = static_cast<size_t>(samples[q]);
    tr.t.push_back(log.t[j]);
    tr.rows.push_back(samples[q]);
    for (size_t g = 0; g < ns; ++g) {
      const double logged = (*signals[g].values)[j];
      tr.logged[g].push_back(logged);
      tr.predicted[g].push_back(logged + residuals[q * ns + g] * signals[g].sigma);
    }
  }
}

}  // namespace fit_detail
}  // namespace omnigen
