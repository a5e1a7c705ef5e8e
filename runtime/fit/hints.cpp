// What to look at when a fit does not converge (omnigen/fit_hints.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "omnigen/fit_hints.hpp"

namespace omnigen {

namespace hints {

struct Group {
  std::string name;     // "wheel angles"
  bool plural;          // "change" or "changes"
  bool angular;         // an angle or an angular rate (deg, rpm, rev apply), else a length or speed (mm, cm)
  bool rate;            // a rate (deg/s, rpm), not an angle
};

// The group of signal `s`, or an empty name.
Group group_of(const std::string& s) {
  if (s.rfind("angle_", 0) == 0) return {"wheel angles", true, true, false};
  if (s.rfind("rate_", 0) == 0) return {"wheel rates", true, true, true};
  if (s == "phi") return {"heading (phi)", false, true, false};
  if (s == "omega") return {"yaw rate (omega)", false, true, true};
  if (s == "x" || s == "y") return {"positions (x, y)", true, false, false};
  if (s == "v1" || s == "v2") return {"body velocities (v1, v2)", true, false, true};
  return {"", false, false, false};
}

std::string times(double r) {
  char b[32];
  std::snprintf(b, sizeof b, r >= 10 ? "%.0fx" : "%.2gx", r);
  return b;
}

// The unit a ratio (logged / predicted change) suggests, or "". Within a factor 1.7: the reference parameters
// are only a start (a platform 25 % heavier than the spec moves 0.8x as fast), and the factors of one group lie
// further apart than 1.7^2 (57.3 and 9.55; 1000 and 100; 1/6.28 and 1/57.3).
std::string unit_for(double r, const Group& g) {
  auto near = [&](double f) { return std::abs(std::log(r / f)) < std::log(1.7); };
  const double deg = 180 / M_PI;
  if (g.angular) {
    if (near(deg)) return std::string("degrees? (a mapping converts them: unit: ") + (g.rate ? "deg/s" : "deg") + ", docs/fit.md)";
    if (near(1 / deg)) return "radians read as degrees? (a mapping's unit: deg on a column in rad)";
    if (g.rate && near(30 / M_PI)) return "rpm? (unit: rpm)";
    if (!g.rate && near(1 / (2 * M_PI))) return "revolutions? (unit: rev)";
  } else {
    if (near(1000)) return std::string("millimetres? (unit: ") + (g.rate ? "mm/s" : "mm") + ")";
    if (near(100)) return std::string("centimetres? (unit: ") + (g.rate ? "cm/s" : "cm") + ")";
  }
  return "";
}

// What the logs' starts give together, group by group.
struct Comparison {
  struct Sum {
    double logged = 0, predicted = 0;
    int n = 0;
  };
  std::map<std::string, Sum> groups;  // by group name
  std::map<std::string, Group> kind;  // group name -> group
  std::vector<std::string> order;     // groups in the order met
  std::vector<std::string> against;   // signals moving against their prediction
  double window_used = 0;
};

// The first second, halved while the prediction leaves the finite numbers or turns the platform by more than
// half a radian (a wrong unit of the inputs can spin the model up fast; past that the motions couple and the
// ratios say little), down to the samples one smoothing window needs. If the platform still turns that far,
// only the wheel angles, wheel rates and yaw rate are compared (`turning`). False: nothing to compare.
bool predict_start(const AnyModel& m, const FitLog& log, const std::vector<double>& params, const OutputErrorOptions& opt, OpenLoop& ol,
                   bool& turning, Comparison& c, FitHints& out) {
  const size_t need = static_cast<size_t>(2 * smoothing_half_width(log.t) + 1);
  bool compared = false;
  for (double window = 1.0;; window /= 2) {
    size_t rows = 0;
    while (rows < log.size() && (log.t[rows] - log.t.front() <= window || rows < need)) ++rows;
    FitLog start;
    start.file = log.file;
    start.t.assign(log.t.begin(), log.t.begin() + static_cast<long>(rows));
    for (const auto& [n, v] : log.columns) start.columns[n].assign(v.begin(), v.begin() + static_cast<long>(rows));
    for (const auto& [n, v] : log.missing) start.missing[n].assign(v.begin(), v.begin() + static_cast<long>(rows));
    // The heading as 0: open_loop reports the predicted heading modulo 2 pi around the logged one, which would
    // hide a heading in degrees; around 0 it is the model's own (unwrapped below). The start heading only
    // turns the predicted x, y, and their pooled change does not depend on it.
    if (start.has("phi")) std::fill(start.columns["phi"].begin(), start.columns["phi"].end(), 0.0);
    try {
      ol = open_loop(m, start, params, opt);
    } catch (const std::exception&) {
      break;  // too short to smooth: nothing to compare
    }
    // The predicted heading change: phi, else the yaw rate times the window.
    double turn = 0;
    for (size_t g = 0; g < ol.trace.signals.size() && !ol.diverged; ++g) {
      const auto& pr = ol.trace.predicted[g];
      if (ol.trace.signals[g] == "phi") {
        double phi = 0;
        for (size_t j = 1; j < pr.size(); ++j) phi += std::remainder(pr[j] - pr[j - 1], 2 * M_PI), turn = std::max(turn, std::abs(phi));
      } else if (ol.trace.signals[g] == "omega") {
        for (double w : pr) turn = std::max(turn, std::abs(w) * (start.t.back() - start.t.front()));
      }
    }
    if (!ol.diverged && (turn <= 0.5 || rows <= need)) {
      compared = true;
      turning = turn > 0.5;
      c.window_used = std::max(c.window_used, start.t.back() - start.t.front());
      break;
    }
    if (rows <= need) {
      out.general.push_back(log.file + ": the model at the reference parameters leaves the finite numbers within the first " +
                            std::to_string(rows) + " samples");
      break;
    }
  }
  return compared;
}

// Per group: the logged and the predicted change from the first sample, pooled over the group's signals.
void compare_groups(const FitLog& log, const OpenLoop& ol, bool turning, Comparison& c) {
  const FitTrace& tr = ol.trace;
  for (size_t g = 0; g < tr.signals.size(); ++g) {
    const Group gr = group_of(tr.signals[g]);
    if (gr.name.empty() || tr.t.empty() || (turning && !gr.angular) || (turning && tr.signals[g] == "phi")) continue;
    std::vector<double> logged = tr.logged[g], predicted = tr.predicted[g];
    if (tr.signals[g] == "phi") {
      // Logged: the log's own heading, unwrapped only at jumps of about 2 pi (a wrap in radians, not a fast
      // turn in degrees); predicted: the model's heading, unwrapped sample to sample.
      for (size_t j = 0; j < logged.size(); ++j) logged[j] = log.at("phi")[static_cast<size_t>(tr.rows[j])];
      for (size_t j = 1; j < logged.size(); ++j) {
        const double d = logged[j] - logged[j - 1];
        if (std::abs(std::abs(d) - 2 * M_PI) < 0.5 * M_PI) logged[j] -= std::copysign(2 * M_PI, d);
        predicted[j] = predicted[j - 1] + std::remainder(predicted[j] - predicted[j - 1], 2 * M_PI);
      }
    }
    const double l0 = logged[0], p0 = predicted[0];
    double ll = 0, pp = 0, lp = 0;
    int n = 0;
    for (size_t j = 0; j < tr.t.size(); ++j) {
      if (log.is_missing(tr.signals[g], static_cast<size_t>(tr.rows[j]))) continue;
      const double a = logged[j] - l0, b = predicted[j] - p0;
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      ll += a * a, pp += b * b, lp += a * b, ++n;
    }
    if (n == 0) continue;
    if (!c.kind.count(gr.name)) c.kind[gr.name] = gr, c.order.push_back(gr.name);
    Comparison::Sum& s = c.groups[gr.name];
    s.logged += ll, s.predicted += pp, s.n += n;
    if (ll > 0 && pp > 0 && lp < -0.5 * std::sqrt(ll * pp)) c.against.push_back(tr.signals[g]);
  }
}

// The advice from the groups' ratios: units, a common factor, signs; and the summary line.
void advise(Comparison& c, FitHints& out) {
  std::vector<double> ratios;
  std::string table;
  for (const auto& name : c.order) {
    const Comparison::Sum& s = c.groups[name];
    const Group& g = c.kind[name];
    if (!(s.predicted > 0)) {
      if (s.logged > 0)
        out.causes.push_back("the logged " + name + (g.plural ? " change" : " changes") +
                             " while the model predicts no motion at the start: are the inputs logged (and in N m)?");
      continue;
    }
    const double r = std::sqrt(s.logged / s.predicted);
    ratios.push_back(r);
    table += (table.empty() ? "" : ", ") + name + " " + times(r);
    if (r > 1 / 3.0 && r < 3) continue;
    const std::string unit = unit_for(r, g);
    const std::string how = r >= 1 ? times(r) + " faster" : times(1 / r) + " slower";
    (unit.empty() ? out.general : out.causes)
        .push_back("the logged " + name + (g.plural ? " change " : " changes ") + how + " than predicted" + (unit.empty() ? "" : ": " + unit));
  }
  // Every group off by one factor (within 15 %) and no unit named for any: the inputs' scale (a cause when the
  // factor is that of mN m against N m) or parameters far from the truth.
  if (ratios.size() >= 2 && out.causes.empty()) {
    const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
    if (*hi / *lo < 1.15 && (*lo >= 3 || *hi <= 1 / 3.0)) {
      const bool milli = std::abs(std::log(*lo * 1000)) < std::log(1.7) || std::abs(std::log(*lo / 1000)) < std::log(1.7);
      (milli ? out.causes : out.general)
          .push_back("every signal is off by the same factor " + times(*lo) +
                     ": the inputs' unit (torques in N m: mN m is 1000x) or parameters far from the truth (--set nearer values)");
    }
  }
  for (const auto& s : c.against)
    out.causes.push_back(s + " moves against its prediction at the start: its sign (the mapping's scale: -1) or the wheel's drive direction (docs/conventions.md)?");
  if (out.causes.empty() && out.general.empty() && !table.empty())
    out.general.push_back("the logged signals and the prediction agree in scale at the start (within 3x), so look at the starting values (--set), "
                          "--max-iterations, --segment, or an effect the model lacks (friction)");
  char head[160];
  std::snprintf(head, sizeof head, "the first %.3g s of each log against the model at the reference parameters (open loop from the first sample)", c.window_used);
  if (!table.empty()) out.summary = std::string(head) + ": logged / predicted change: " + table;
}

}  // namespace hints

// `params` are the reference (starting) parameters.
FitHints fit_hints(const AnyModel& m, const std::vector<FitLog>& logs, const std::vector<double>& params, const OutputErrorOptions& opt) {
  FitHints out;
  hints::Comparison c;
  for (const FitLog& log : logs) {
    if (log.size() < 2) continue;
    const double dt = (log.t.back() - log.t.front()) / static_cast<double>(log.size() - 1);
    if (dt > 0.5) {
      char b[160];
      std::snprintf(b, sizeof b, "%s: the time step is %.3g s: milliseconds read as seconds? (time: {column: t, unit: ms})", log.file.c_str(), dt);
      out.causes.push_back(b);
    }
    OpenLoop ol;
    bool turning = false;
    if (hints::predict_start(m, log, params, opt, ol, turning, c, out)) hints::compare_groups(log, ol, turning, c);
  }
  hints::advise(c, out);
  return out;
}

}  // namespace omnigen
