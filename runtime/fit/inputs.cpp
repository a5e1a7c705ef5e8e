// Predicted inputs (omnigen/fit_inputs.hpp): the generated inverse dynamics along the smoothed logged motion.
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "omnigen/fit_inputs.hpp"

namespace omnigen {

// Over every signal of every trace together (one R^2 for all currents of all logs, say).
SignalFit pooled_signal_fit(const std::vector<const FitTrace*>& traces) {
  FitTrace all;
  all.signals = {"all"};
  all.logged.resize(1);
  all.predicted.resize(1);
  for (const FitTrace* tr : traces)
    for (size_t g = 0; g < tr->signals.size(); ++g)
      for (size_t j = 0; j < tr->t.size(); ++j) {
        if (!std::isfinite(tr->predicted[g][j])) continue;
        all.logged[0].push_back(tr->logged[g][j]);
        all.predicted[0].push_back(tr->predicted[g][j]);
        all.t.push_back(tr->t[j]);
      }
  return trace_fit(all, FitLog{}).at("all");
}

// `t_from`: only samples at least this long after the log's first sample (e.g. 2 s: the steady state). The first
// and last `half` samples (one-sided derivatives) and samples whose input is missing are left out.
InputPrediction predict_inputs(const AnyModel& m, const FitLog& log, const std::vector<double>& params, double t_from) {
  if (!m.inverse_dynamics) throw std::invalid_argument("model " + m.name + " has no inverse dynamics in body accelerations");
  for (const auto& u : m.input_names)
    if (!log.has(u)) throw std::invalid_argument("log " + log.file + " has no column for input " + u);
  const BodyKinematics kin = body_kinematics(m, params, log);
  std::vector<double> c(static_cast<size_t>(m.nc) + 1), x(static_cast<size_t>(m.nx), 0.0), u(static_cast<size_t>(m.nu));
  m.prepare(params.data(), c.data());
  const int npose = m.nx - m.nz;
  InputPrediction out;
  FitTrace& tr = out.trace;
  tr.file = log.file;
  tr.signals = m.input_names;
  tr.logged.resize(static_cast<size_t>(m.nu));
  tr.predicted.resize(static_cast<size_t>(m.nu));
  const size_t n = log.size(), half = static_cast<size_t>(kin.half);
  for (size_t j = half; j + half < n; ++j) {
    if (log.t[j] - log.t.front() < t_from) continue;
    bool missing = false;
    for (const auto& name : m.input_names) missing = missing || log.is_missing(name, j);
    if (missing) continue;
    for (int a = 0; a < m.nz; ++a) x[static_cast<size_t>(npose + a)] = kin.z[j][static_cast<size_t>(a)];
    m.inverse_dynamics(x.data(), kin.zdot[j].data(), c.data(), u.data());
    tr.t.push_back(log.t[j]);
    tr.rows.push_back(static_cast<int>(j));
    for (int i = 0; i < m.nu; ++i) {
      tr.logged[static_cast<size_t>(i)].push_back(log.at(m.input_names[static_cast<size_t>(i)])[j]);
      tr.predicted[static_cast<size_t>(i)].push_back(u[static_cast<size_t>(i)]);
    }
  }
  out.fit = trace_fit(tr, log);
  out.pooled = pooled_signal_fit({&tr});
  return out;
}

}  // namespace omnigen
