// omnisim: evaluate, simulate and plan with generated models. Exit status: 0 success, 2 bad input, 1 internal failure.
#include <unistd.h>

#include <cmath>
#include <cstdlib>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bundled_models.hpp"
#include "models.hpp"
#include "omnigen/input_series.hpp"
#include "omnigen/integrate.hpp"
#include "omnigen/contact.hpp"
#include "omnigen/plan.hpp"
#include "omnigen/simulate.hpp"
#include "omnigen/simulate_stream.hpp"
#include "omnigen/time_scaling.hpp"
#include "omnigen/sphere_motion.hpp"
#include "omnigen/track.hpp"
#include "options.hpp"
#include "fit.hpp"
#include "slip.hpp"
#include "output.hpp"
#include "safe_text.hpp"
#include "sphere_plan.hpp"
#include "command_line.hpp"

namespace {

using namespace omnigen;
using namespace omnisim;

// The options every model command takes.
void model_options(CLI::App* c) {
  c->add_option("--model", "a compiled-in model (omnisim list) or the path of a spec: generated, compiled and cached\n"
                           "(in $OMNIGEN_CACHE_DIR, else $XDG_CACHE_HOME/omnigen, else ~/.cache/omnigen)")->option_text("M");
  c->add_option("--formalism", "quasi (default), chaplygin or pseudoinverse")->option_text("F");
  c->add_option("--param", "parameters (default: the spec's values)")->option_text("k=v,...");
}

// The flags of the run length and the outputs (simulate, plan).
void run_options(CLI::App* c) {
  c->add_option("--t-end", "the end time T in s (rows at 0, D, ..., T: a whole number of steps)")->option_text("T");
  c->add_option("--dt", "the output step D in s")->option_text("D");
  c->add_option("-o", "the CSV (written whole or not at all; default stdout)")->option_text("out.csv");
  c->add_option("--plot", "draw the CSV's columns into a figure (gnuplot)")->option_text("out.png|svg");
}

struct Setup {
  const AnyModel* model;
  std::vector<double> x, u, p, c;
};

Setup setup(const Options& o, const std::string& state_option) {
  Setup s{&find_model(o), {}, {}, {}, {}};
  const AnyModel& m = *s.model;
  s.u.assign(static_cast<size_t>(m.nu), 0.0);
  s.p = m.default_params;
  s.c.assign(static_cast<size_t>(m.nc) + 1, 0.0);
  if (o.count("--input")) assign(o.at("--input"), m.input_names, s.u, "--input");
  if (o.count("--param")) assign(o.at("--param"), m.param_names, s.p, "--param");
  m.prepare(s.p.data(), s.c.data());
  s.x = state_from(m, s.c, o.count(state_option) ? o.at(state_option) : "", state_option);
  return s;
}

// Why a model has no reactions: the pseudo-inverse model is Lagrange's equations in independent wheel angles.
std::string no_reactions(const AnyModel& m) {
  return "none: the " + m.formalism + " model (Lagrange's equations in independent wheel angles) has no constraint multipliers";
}

// A number for people: 4 significant digits.
std::string fmt_short(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// What to say instead of contact numbers for a model without contact routines.
std::string no_contact_note(const AnyModel& m) {
  if (m.formalism == "pseudoinverse" || m.formalism == "pseudoinverse_nh")
    return "contact: the " + m.formalism + " model has no constraint forces (no contact forces or normal loads)";
  return "contact: this model has no contact routines (the quasi-velocity and Chaplygin models of plane vehicles and sphere models have them)";
}

int cmd_eval(const Options& o) {
  Setup s = setup(o, "--state");
  const AnyModel& m = *s.model;
  std::vector<double> f(static_cast<size_t>(m.nx)), r(static_cast<size_t>(m.nw)), l(static_cast<size_t>(m.nw)), e(1);
  m.rhs(s.x.data(), s.u.data(), s.c.data(), f.data());
  m.wheel_rates(s.x.data(), s.c.data(), r.data());
  if (m.reactions) m.reactions(s.x.data(), s.u.data(), s.c.data(), l.data());
  m.energy(s.x.data(), s.c.data(), e.data());
  using Json = nlohmann::ordered_json;  // escapes every name; non-UTF-8 bytes become U+FFFD
  auto object = [](const std::vector<std::string>& names, const std::string& prefix, const std::vector<double>& v) {
    Json out = Json::object();
    for (size_t i = 0; i < v.size(); ++i) out[prefix + names[i]] = v[i];
    return out;
  };
  const bool contact = has_contact(m);
  ContactSample cs;
  if (contact) cs = contact_at(m, s.c, s.x.data(), s.u.data());
  if (o.count("--json")) {
    Json j = {{"xdot", object(m.state_names, "", f)}, {"wheel_rates", object(m.wheel_names, "rate_", r)},
              {"reactions", m.reactions ? object(m.wheel_names, "lambda_", l) : Json(no_reactions(m))}, {"energy", e[0]}};
    j["normal_loads"] = contact ? object(m.wheel_names, "N_", cs.N) : Json(nullptr);
    Json forces = contact ? Json::object() : Json(nullptr), util = contact ? Json::object() : Json(nullptr);
    for (size_t i = 0; contact && i < cs.N.size(); ++i) {
      forces[m.wheel_names[i]] = cs.force(i);  // [Fx, Fy]; [Fx, Fy, Fz] on a sphere
      if (m.mu_given[i]) util["util_" + m.wheel_names[i]] = cs.util[i];  // inf (lift-off with force) becomes null
    }
    j["contact_forces"] = forces;
    j["utilisation"] = util;
    std::cout << j.dump(-1, ' ', false, Json::error_handler_t::replace) << "\n";
    if (!contact) std::cerr << no_contact_note(m) << "\n";
    return 0;
  }
  for (size_t i = 0; i < f.size(); ++i) std::cout << "d" << m.state_names[i] << "/dt = " << fmt(f[i]) << "\n";
  for (size_t i = 0; i < r.size(); ++i) std::cout << "rate_" << m.wheel_names[i] << " = " << fmt(r[i]) << "\n";
  if (m.reactions)
    for (size_t i = 0; i < l.size(); ++i) std::cout << "lambda_" << m.wheel_names[i] << " = " << fmt(l[i]) << "\n";
  else
    std::cout << "reactions: " << no_reactions(m) << "\n";
  std::cout << "energy = " << fmt(e[0]) << "\n";
  if (!contact) {
    std::cout << no_contact_note(m) << "\n";
    return 0;
  }
  const std::vector<std::string> names = contact_columns(m);
  const std::vector<double> values = contact_values(m, cs);
  for (size_t i = 0; i < names.size(); ++i) std::cout << names[i] << " = " << fmt(values[i]) << "\n";
  return 0;
}

// simulate's options, checked in the order users meet them (the model is looked up between the flags about the
// run and those about the model).
struct SimulateRequest {
  double t_end, dt;
  std::string method, hold;
  Setup s;
  bool ros;
  double rtol;
};

SimulateRequest simulate_request(const Options& o) {
  double t_end, dt;
  times(o, "simulate", t_end, dt);
  const std::string method = o.count("--method") ? o.at("--method") : "dopri5";
  if (method != "dopri5" && method != "rk4" && method != "ros2")
    throw UserError("--method expects dopri5, rk4 or ros2, got '" + method + "'");
  const std::string hold = o.count("--hold") ? o.at("--hold") : "zoh";
  if (hold != "zoh" && hold != "linear") throw UserError("--hold expects zoh or linear, got '" + hold + "'");
  if (o.count("--hold") && !o.count("--input-csv")) throw UserError("--hold applies to --input-csv only");
  if (o.count("--plot")) check_plot_path(o.at("--plot"));
  if (o.count("--rtol") && method == "rk4") throw UserError("--rtol applies to dopri5 and ros2; rk4 takes fixed steps of --dt");
  Setup s = setup(o, "--init");
  const AnyModel& m = *s.model;
  const bool ros = o.count("--ros-names") > 0;
  if (ros && m.surface != "plane")
    throw UserError("--ros-names: odometry columns (pose x, y, yaw; twist in the body frame) are for a vehicle on the plane; " + m.name +
                   " rolls on a sphere");
  const double rtol = o.count("--rtol") ? number(o.at("--rtol"), "--rtol") : (method == "ros2" ? 1e-8 : 1e-10);
  if (!(rtol >= 1e-14 && rtol < 1)) throw UserError("--rtol: expected a tolerance in [1e-14, 1), got " + o.at("--rtol"));
  return {t_end, dt, method, hold, std::move(s), ros, rtol};
}

// The integrated state at the start: the model's, the wheel angles from 0 and, on a sphere whose header does not
// carry it, the orientation alongside (from the initial vertical).
Vec initial_state(const AnyModel& m, const std::vector<double>& x, const SimulateOptions& opt) {
  Vec x0 = Vec::Zero(integrated_size(m, opt));
  x0.head(m.nx) = Eigen::Map<const Vec>(x.data(), m.nx);
  if (opt.alongside.n) {
    const Quaternion q0 = orientation_from_vertical(x.data() + 3);
    for (int k = 0; k < 4; ++k) x0(alongside_offset(m, opt) + k) = q0[static_cast<size_t>(k)];
  }
  return x0;
}

// An --input-csv is streamed: read and simulated in chunks of rows (simulate_stream.hpp), never held whole. Rows
// per chunk: 65536; OMNISIM_INPUT_CHUNK_ROWS overrides it (the tests use tiny chunks to compare chunked against
// whole runs). Errors in the header or the first chunk come from here, before any output.
std::optional<InputCsvStream> input_stream(const Options& o, const AnyModel& m, const std::vector<double>& u, const std::string& hold) {
  if (!o.count("--input-csv")) return std::nullopt;
  std::size_t chunk_rows = InputCsvStream::kDefaultChunkRows;
  if (const char* env = std::getenv("OMNISIM_INPUT_CHUNK_ROWS"); env && std::atol(env) >= 2) chunk_rows = static_cast<std::size_t>(std::atol(env));
  return std::make_optional<InputCsvStream>(o.at("--input-csv"), m.input_names, u, hold == "zoh" ? Hold::zero_order : Hold::linear, chunk_rows);
}

// What simulate's CSV holds besides the states: which wheel rates are not states.
struct SimulateColumns {
  std::vector<std::string> names;
  std::vector<int> rate_cols;
  bool body, contact, sphere, ros;
};

// Columns: t, states, body velocities and wheel rates that are not states, reactions if the model has them, the
// contact columns, on a sphere the orientation and contact points, the wheel angles, the inputs applied (as fit
// reads them) and with --ros-names nav_msgs/Odometry's fields (REP-103 frames, the same as ours:
// docs/conventions.md): the pose of the body frame in the world (position, yaw, and the orientation as the
// quaternion (0, 0, qz, qw)), the twist in the body frame (child_frame_id base_link): linear x, y and angular z.
SimulateColumns simulate_columns(const AnyModel& m, bool ros) {
  SimulateColumns c;
  c.names = {"t"};
  c.names.insert(c.names.end(), m.state_names.begin(), m.state_names.end());
  c.body = !m.is_quasi();
  if (c.body) c.names.insert(c.names.end(), {"v1", "v2", "omega"});
  for (int w = 0; w < m.nw; ++w) {
    const std::string name = "rate_" + m.wheel_names[static_cast<size_t>(w)];
    if (std::find(m.state_names.begin(), m.state_names.end(), name) == m.state_names.end())
      c.names.push_back(name), c.rate_cols.push_back(w);
  }
  if (m.reactions)
    for (const auto& w : m.wheel_names) c.names.push_back("lambda_" + w);
  c.contact = has_contact(m);
  if (c.contact) {
    const std::vector<std::string> cc = contact_columns(m);
    c.names.insert(c.names.end(), cc.begin(), cc.end());
  }
  c.sphere = on_sphere(m);
  if (c.sphere) {
    const std::vector<std::string> sc = sphere_columns(m);
    c.names.insert(c.names.end(), sc.begin(), sc.end());
  }
  for (const auto& w : m.wheel_names) c.names.push_back("angle_" + w);
  c.names.insert(c.names.end(), m.input_names.begin(), m.input_names.end());
  c.ros = ros;
  if (ros) c.names.insert(c.names.end(), {"pose_x", "pose_y", "pose_yaw", "pose_qz", "pose_qw", "twist_vx", "twist_vy", "twist_wz"});
  return c;
}

// One CSV row per output time, in the columns of `cols`; the contact samples go into `summary`.
Observer simulate_row_writer(std::ostream& csv, const AnyModel& m, const std::vector<double>& c, const SimulateColumns& cols,
                             const SimulateOptions& opt, ContactSummary& summary) {
  const int q_state = cols.sphere ? quaternion_index(m) : -1;
  const int q_alongside = alongside_offset(m, opt);
  return [&csv, &m, &c, &cols, &summary, q_state, q_alongside, r = std::vector<double>(static_cast<size_t>(m.nw)),
          l = std::vector<double>(static_cast<size_t>(m.nw))](double t, const double* x, const double* u) mutable {
    csv << fmt(t);
    for (int i = 0; i < m.nx; ++i) csv << "," << fmt(x[i]);
    if (cols.body) {
      double z[3];
      body_velocity_of(m, c, x, z);
      csv << "," << fmt(z[0]) << "," << fmt(z[1]) << "," << fmt(z[2]);
    }
    m.wheel_rates(x, c.data(), r.data());
    for (int w : cols.rate_cols) csv << "," << fmt(r[static_cast<size_t>(w)]);
    if (m.reactions) {
      m.reactions(x, u, c.data(), l.data());
      for (double v : l) csv << "," << fmt(v);
    }
    if (cols.contact) {
      const ContactSample cs = contact_at(m, c, x, u);
      summary.add(t, cs);
      for (double v : contact_values(m, cs)) csv << "," << fmt(v);
    }
    if (cols.sphere) {
      const double* q = x + (q_state < 0 ? q_alongside : q_state);
      if (q_state < 0)
        for (int k = 0; k < 4; ++k) csv << "," << fmt(q[k]);
      for (double v : contact_points(m, c, q)) csv << "," << fmt(v);
    }
    for (int i = 0; i < m.nw; ++i) csv << "," << fmt(x[m.nx + i]);
    for (int i = 0; i < m.nu; ++i) csv << "," << fmt(u[i]);
    if (cols.ros) {
      double z[3];
      body_velocity_of(m, c, x, z);
      csv << "," << fmt(x[0]) << "," << fmt(x[1]) << "," << fmt(x[2]) << "," << fmt(std::sin(x[2] / 2)) << "," << fmt(std::cos(x[2] / 2))
          << "," << fmt(z[0]) << "," << fmt(z[1]) << "," << fmt(z[2]);
    }
    csv << "\n";
  };
}

int cmd_simulate(const Options& o) {
  SimulateRequest req = simulate_request(o);
  Setup& s = req.s;
  const AnyModel& m = *s.model;
  const std::vector<double> out_times = output_times(req.t_end, req.dt);
  SimulateOptions opt;
  opt.wheel_angles = true;  // angle_<wheel> columns, from 0 at the start: a run that omnisim fit reads back
  // On a sphere: the orientation (integrated alongside unless the state carries it) and the contact points.
  if (on_sphere(m) && quaternion_index(m) < 0) opt.alongside = quaternion_alongside(m);
  const Vec x0 = initial_state(m, s.x, opt);
  std::optional<InputCsvStream> stream = input_stream(o, m, s.u, req.hold);
  const InputFn input = [&](double, const double*, double* u) { std::copy(s.u.begin(), s.u.end(), u); };
  opt.method = req.method == "rk4" ? Method::rk4 : req.method == "ros2" ? Method::ros2 : Method::dopri5;
  opt.rtol = req.rtol;

  const SimulateColumns cols = simulate_columns(m, req.ros);
  CsvOutput sink(o, m.name + " (" + m.formalism + ")");
  if (!m.reactions) sink.out() << "# reactions: " << no_reactions(m) << "\n";  // a comment: readers skip it
  sink.header(cols.names);
  ContactSummary summary;
  opt.observer = simulate_row_writer(sink.out(), m, s.c, cols, opt, summary);
  if (stream) simulate_streamed(m, s.c, *stream, x0, out_times, opt);
  else simulate(m, s.c, input, x0, out_times, opt);
  sink.finish();
  std::cerr << (cols.contact ? contact_summary_line(m, summary) : no_contact_note(m)) << "\n";
  return 0;
}

// --duration T or --speed v of a built-in path (Eq. 4.6/4.7 take 1 s): the path run in T seconds, or in the time
// its reference point needs at the mean speed v (T = length / v). Printed on stderr when given.
PoseTrajectory with_duration(const Options& o, const PoseTrajectory& path, const std::string& kind) {
  if (o.count("--duration") && o.count("--speed")) throw UserError("--duration and --speed exclude each other (the speed sets the duration)");
  double T = 1;
  if (o.count("--duration")) {
    const std::string& text = o.at("--duration");
    try {
      T = number(text, "--duration");
    } catch (const UserError&) {
      T = -1;
    }
    if (!(T > 0) || T > 1e6) throw UserError("--duration: expected the path's duration in seconds, a number in (0, 1e6], got '" + text + "'");
    std::cerr << "plan: " << kind << " in " << fmt(T) << " s\n";
  } else if (o.count("--speed")) {
    const std::string& text = o.at("--speed");
    double v = -1;
    try {
      v = number(text, "--speed");
    } catch (const UserError&) {
    }
    if (!(v > 0)) throw UserError("--speed: expected the mean speed of the reference point along the path in m/s, a positive number, got '" + text + "'");
    const double length = path_length(path, 1.0);
    if (!(length > 1e-12))
      throw UserError("--speed: the " + kind + " path does not move the reference point (l0 = 0: a turn on the spot); give --duration instead");
    T = length / v;
    if (T > 1e6) throw UserError("--speed " + text + ": the path would take " + fmt(T) + " s; expected at most 1e6 s");
    std::cerr << "plan: " << kind << " in " << fmt(T) << " s (" << fmt(length) << " m at a mean " << text << " m/s)\n";
  }
  return T == 1 ? path : time_scaled(path, T);
}

// The trajectory of --trajectory with its --set values; `extra` collects the --set names the caller handles.
PoseTrajectory trajectory(const Options& o, std::vector<std::pair<std::string, double>>& extra, double& last_time) {
  const std::string kind = o.at("--trajectory");
  std::vector<std::pair<std::string, double>> set = o.count("--set") ? pairs(o.at("--set"), "--set") : decltype(set){};
  std::vector<std::string> names;
  std::vector<double> v;
  const bool csv = kind != "line-rotate" && kind != "sine";
  if (kind == "line-rotate") names = {"l0", "psi0"}, v = {1.0, 2 * 3.14159265358979323846};  // Example 1
  else if (kind == "sine") names = {"R", "l0"}, v = {0.1, 1.0};                             // Example 2
  else names = {"smooth"}, v = {0.0};
  const bool track = o.count("--track") > 0;
  for (const auto& [k, val] : set) {
    const auto it = std::find(names.begin(), names.end(), k);
    if (it != names.end()) v[static_cast<size_t>(it - names.begin())] = val;
    else if (track && (k == "kp" || k == "kd")) extra.emplace_back(k, val);
    else {
      std::vector<std::string> valid = names;
      if (track) valid.insert(valid.end(), {"kp", "kd"});
      throw UserError("--set: unknown name '" + k + "' for --trajectory " + kind + " (expected one of: " + join(valid) + ")");
    }
  }
  last_time = 1e300;
  if (!csv) {
    if (kind == "sine" && !(v[1] > 0)) throw UserError("--set l0: expected a positive period length");
    const PoseTrajectory path = kind == "line-rotate" ? line_rotate(v[0], v[1]) : sine(v[0], v[1]);
    return with_duration(o, path, kind);
  }
  if (o.count("--duration") || o.count("--speed"))
    throw UserError(std::string(o.count("--duration") ? "--duration" : "--speed") +
                   " applies to line-rotate and sine; a CSV of poses has its own times");
  if (!(kind.size() > 4 && kind.compare(kind.size() - 4, 4, ".csv") == 0))
    throw UserError("--trajectory expects line-rotate, sine or a CSV file of poses (t, x, y, phi), got '" + kind + "'");
  if (v[0] < 0) throw UserError("--set smooth: expected alpha >= 0");
  const CsvTable table = read_csv(kind);
  for (const char* need : {"t", "x", "y", "phi"}) (void)table.column(need);
  last_time = table.column("t").back();
  return spline_trajectory(table, v[0]);
}

// --weights tau_<wheel>=w,...: positive, and only where the torques are not unique (more torques than velocity
// equations). Empty without the option.
std::vector<double> plan_weights(const Options& o, const AnyModel& m) {
  std::vector<double> weights;
  if (!o.count("--weights")) return weights;
  weights.assign(static_cast<size_t>(m.nu), 1.0);
  assign(o.at("--weights"), m.input_names, weights, "--weights");
  for (size_t i = 0; i < weights.size(); ++i)
    if (!(weights[i] > 0)) throw UserError("--weights " + m.input_names[i] + ": expected a positive weight");
  if (m.nx - 3 >= m.nu)
    throw UserError("--weights: the " + m.formalism + " model has as many velocity equations as torques, so its torques "
                   "are unique and weights do not apply");
  return weights;
}

// --max-utilisation: the same path with the slowest-where-needed timing (time_scaling.hpp); rows every
// duration / round(duration / dt). Rescales traj, t_end and dt; returns the line for stderr.
std::string scale_to_utilisation(const Options& o, const AnyModel& m, const std::vector<double>& c, const std::vector<double>& weights,
                                 double max_util, PoseTrajectory& traj, double& t_end, double& dt) {
  TimeScalingOptions opt;
  opt.max_utilisation = max_util, opt.weights = weights;
  opt.intervals = static_cast<int>(std::clamp(4 * std::lround(t_end / dt), 2000L, 100000L));  // 4 per row, bounded
  TimeScaling ts;
  try {
    ts = time_scale(m, c, traj, t_end, opt);
  } catch (const TimeScalingError& e) {
    throw UserError("--max-utilisation " + o.at("--max-utilisation") + ": " + e.what());
  }
  traj = scaled_trajectory(traj, ts);
  const std::string note = ts.unchanged ? "time scaling: the original timing already keeps every wheel at utilisation <= " +
                                              o.at("--max-utilisation") + "; duration " + fmt_short(t_end) + " s unchanged"
                                        : "time scaling: utilisation <= " + o.at("--max-utilisation") + ": duration " +
                                              fmt_short(t_end) + " s -> " + fmt_short(ts.duration) + " s (x" +
                                              fmt_short(ts.duration / t_end) + "); slowest ds/dt = " + fmt_short(ts.min_sdot) +
                                              " at t = " + fmt_short(ts.min_sdot_time);
  dt = ts.duration / static_cast<double>(std::max(1L, std::lround(ts.duration / dt)));
  t_end = ts.duration;
  return note;
}

// The columns both plans end with: the torques, the reactions if the model has them, the contact columns.
void add_torque_columns(std::vector<std::string>& columns, const AnyModel& m, const std::vector<std::string>& contact_cols) {
  for (const auto& n : m.input_names) columns.push_back(n);
  if (m.reactions)
    for (const auto& w : m.wheel_names) columns.push_back("lambda_" + w);
  columns.insert(columns.end(), contact_cols.begin(), contact_cols.end());
}

// The open-loop plan: t, pose, its first and second derivatives, torques, reactions, contact.
void write_plan(CsvOutput& sink, const AnyModel& m, const std::vector<double>& c, const PoseTrajectory& traj, double t_end, double dt,
                const std::vector<double>& weights, const std::vector<std::string>& contact_cols, ContactSummary& summary) {
  std::vector<std::string> columns = {"t", "x", "y", "phi", "xdot", "ydot", "phidot", "xddot", "yddot", "phiddot"};
  add_torque_columns(columns, m, contact_cols);
  sink.header(columns);
  std::ostream& csv = sink.out();
  const bool contact = !contact_cols.empty();
  for (const auto& r : plan(m, c, traj, t_end, dt, weights)) {
    csv << fmt(r.t);
    for (double v : r.pose.p) csv << "," << fmt(v);
    for (double v : r.pose.v) csv << "," << fmt(v);
    for (double v : r.pose.a) csv << "," << fmt(v);
    for (double v : r.tau) csv << "," << fmt(v);
    for (double v : r.lambda) csv << "," << fmt(v);
    if (contact) {
      double q[6], zdot[3];
      body_motion(r.pose, q, zdot);  // pose and body velocities, then the model's own state
      const std::vector<double> xm = state_from_body(m, c, q, q + 3);
      const ContactSample cs = contact_at(m, c, xm.data(), r.tau.data());
      summary.add(r.t, cs);
      for (double v : contact_values(m, cs)) csv << "," << fmt(v);
    }
    csv << "\n";
  }
}

// --track: the closed loop from --init (computed torque + PD, --set kp, kd), simulated and written: t, pose, body
// velocities, the reference pose, torques, reactions, contact.
void write_tracking(CsvOutput& sink, const Options& o, const AnyModel& m, const std::vector<double>& c, const PoseTrajectory& traj,
                    double t_end, double dt, const std::vector<double>& weights, const std::vector<std::pair<std::string, double>>& extra,
                    const std::vector<std::string>& contact_cols, ContactSummary& summary) {
  TrackingGains gains;
  gains.weights = weights;
  for (const auto& [k, v] : extra) (k == "kp" ? gains.kp : gains.kd) = v;
  // Start on the trajectory, at the pose and body velocities --init does not name.
  double q0[6], zdot[3];
  body_motion(traj(0), q0, zdot);
  std::vector<double> pose_body(q0, q0 + 6);
  if (o.count("--init")) assign(o.at("--init"), {"x", "y", "phi", "v1", "v2", "omega"}, pose_body, "--init");
  const std::vector<double> start = state_from_body(m, c, pose_body.data(), pose_body.data() + 3);
  const std::vector<double> ts = output_times(t_end, dt);
  const auto xs = track(m, c, traj, gains, Eigen::Map<const Vec>(start.data(), m.nx), ts);
  std::vector<std::string> columns = {"t", "x", "y", "phi", "v1", "v2", "omega", "x_ref", "y_ref", "phi_ref"};
  add_torque_columns(columns, m, contact_cols);
  sink.header(columns);
  std::ostream& csv = sink.out();
  const bool contact = !contact_cols.empty();
  std::vector<double> u(static_cast<size_t>(m.nu)), l(static_cast<size_t>(m.nw));
  for (size_t k = 0; k < xs.size(); ++k) {
    tracking_torques(m, c, traj, gains, ts[k], xs[k].data(), u.data());
    const PoseSample ref = traj(ts[k]);
    double z[3];
    body_velocity_of(m, c, xs[k].data(), z);
    csv << fmt(ts[k]);
    for (int i = 0; i < 3; ++i) csv << "," << fmt(xs[k](i));
    for (double v : z) csv << "," << fmt(v);
    for (double v : ref.p) csv << "," << fmt(v);
    for (double v : u) csv << "," << fmt(v);
    if (m.reactions) {
      m.reactions(xs[k].data(), u.data(), c.data(), l.data());
      for (double v : l) csv << "," << fmt(v);
    }
    if (contact) {
      const ContactSample cs = contact_at(m, c, xs[k].data(), u.data());
      summary.add(ts[k], cs);
      for (double v : contact_values(m, cs)) csv << "," << fmt(v);
    }
    csv << "\n";
  }
}

int cmd_plan(const Options& o) {
  double t_end, dt;
  times(o, "plan", t_end, dt);
  const double max_util = o.count("--max-utilisation") ? number(o.at("--max-utilisation"), "--max-utilisation") : 0.0;
  if (o.count("--max-utilisation") && !(max_util > 0))
    throw UserError("--max-utilisation: expected a positive limit on |F| / (mu N), got '" + o.at("--max-utilisation") + "'");
  if (!o.count("--trajectory")) throw UserError("plan expects --trajectory line-rotate|sine|F.csv");
  if (o.count("--init") && !o.count("--track")) throw UserError("--init applies to plan --track only");
  if (o.count("--plot")) check_plot_path(o.at("--plot"));
  Setup s = setup(o, "--no-state");
  const AnyModel& m = *s.model;
  if (on_sphere(m)) return plan_on_sphere(o, m, s.c, t_end, dt);  // a turn about a body axis (docs/sphere.md)
  std::vector<std::pair<std::string, double>> extra;
  double last_time;
  PoseTrajectory traj = trajectory(o, extra, last_time);
  const std::vector<double> weights = plan_weights(o, m);
  if (t_end > last_time * (1 + 1e-12))
    throw UserError("--t-end " + fmt(t_end) + " is after the trajectory's last time " + fmt(last_time));
  const std::string scaled_note =
      o.count("--max-utilisation") ? scale_to_utilisation(o, m, s.c, weights, max_util, traj, t_end, dt) : std::string();

  const std::vector<std::string> contact_cols = has_contact(m) ? contact_columns(m) : std::vector<std::string>{};
  ContactSummary summary;
  CsvOutput sink(o, m.name + (o.count("--track") ? ": tracking " : ": plan along ") + o.at("--trajectory") +
                        (o.count("--init") ? " from " + o.at("--init") : "") +
                        (scaled_note.empty() ? "" : ", utilisation <= " + o.at("--max-utilisation") + ": " + fmt_short(t_end) + " s"));
  if (o.count("--track")) write_tracking(sink, o, m, s.c, traj, t_end, dt, weights, extra, contact_cols, summary);
  else write_plan(sink, m, s.c, traj, t_end, dt, weights, contact_cols, summary);
  sink.finish();
  if (!scaled_note.empty()) std::cerr << scaled_note << "\n";
  std::cerr << (has_contact(m) ? contact_summary_line(m, summary) : no_contact_note(m)) << "\n";
  return 0;
}

int cmd_list() {
  std::string last;
  for (const auto& m : bundled_models()) {
    if (m.spec == last) continue;
    last = m.spec;
    std::vector<std::string> f;
    for (const auto& k : bundled_models())
      if (k.spec == m.spec) f.push_back(k.formalism);
    std::cout << m.spec << " (" << join(f) << "; " << m.nw << " wheels)\n";
  }
  return 0;
}

// The command line: the commands, each option declared once with its help, parsed by CLI11; the command's own
// checks follow (their messages are in docs/cli.md and tests/cli/).
int run(int argc, char** argv) {
  CLI::App app("evaluate, simulate, plan and fit with generated models", "omnisim");
  auto help = command_line::setup(app);
  help->synopsis(&app, "omnisim <command> [options]     (omnisim <command> --help for its options)");
  bool version = false;
  app.add_flag("--version", version, "print the version");
  app.footer("Names (docs/conventions.md): states x, y, phi, v1, v2, omega (quasi) or x, y, phi, rate_<wheel>... (chaplygin,\n"
             "pseudoinverse); every formalism also takes v1, v2, omega in --state/--init. Inputs tau_<wheel>.\n"
             "Exit status: 0 success, 2 bad input (the command line, a spec, a CSV, a mapping: file:line:column), 1 failure.");
  std::map<const CLI::App*, std::function<int()>> run_of;

  CLI::App* list = command_line::command(app, *help, "list", "the compiled-in models and their formalisms", "omnisim list");
  run_of[list] = [] { return cmd_list(); };

  CLI::App* eval = command_line::command(
      app, *help, "eval", "xdot, wheel rates, reactions and energy at one state (text or --json)",
      "omnisim eval --model M --state k=v,... [--input k=v,...] [--param k=v,...] [--formalism F] [--json]",
      "Prints xdot, wheel_rates (rate_<wheel>), reactions (lambda_<wheel>; null for formalisms without them) and\n"
      "energy; --json as one object with those keys. Names not given are 0.");
  model_options(eval);
  eval->add_option("--state", "the state (names not given are 0)")->option_text("k=v,...");
  eval->add_option("--input", "the inputs tau_<wheel> (default 0)")->option_text("k=v,...");
  eval->add_flag("--json")->description("one JSON object with the keys xdot, wheel_rates, reactions, energy and the contact's");

  CLI::App* simulate = command_line::command(
      app, *help, "simulate", "integrate from an initial state under constant inputs or an input CSV; CSV out, --plot",
      "omnisim simulate --model M --t-end T --dt D [--init k=v,...] [--input k=v,... | --input-csv F\n"
      "                        [--hold zoh|linear]] [--param k=v,...] [--formalism F] [--method dopri5|rk4|ros2]\n"
      "                        [--rtol R] [-o out.csv] [--plot out.png|svg] [--ros-names]",
      "CSV: t, the states, v1, v2, omega (if not states), rate_<wheel> (if not states), lambda_<wheel> (quasi),\n"
      "the contact columns (docs/contact.md), angle_<wheel> (integrated from 0) and the inputs applied (tau_<wheel>):\n"
      "omnisim fit reads the file as it is. On a sphere also q0..q3 (orientation, body to sphere-fixed) and per wheel\n"
      "its contact point cx_, cy_, cz_, lon_, lat_<wheel> (unit vector, rad; docs/sphere.md), before the angles.");
  model_options(simulate);
  run_options(simulate);
  simulate->add_option("--init", "the initial state (names not given are 0)")->option_text("k=v,...");
  simulate->add_option("--input", "constant inputs tau_<wheel> (default 0)")->option_text("k=v,...");
  simulate->add_option("--input-csv", "a CSV with t and some of tau_<wheel> (others from --input, else 0); held at the\n"
                                      "end values outside its time range")->option_text("F");
  simulate->add_option("--hold", "between the CSV's samples: held (zoh, default) or interpolated (linear)")->option_text("zoh|linear");
  simulate->add_option("--method", "dopri5 (adaptive, default rtol 1e-10), rk4 (fixed step --dt), ros2 (linearly\n"
                                   "implicit with the generated jac_x, for stiff runs; default rtol 1e-8)")->option_text("dopri5|rk4|ros2");
  simulate->add_option("--rtol", "the relative tolerance of dopri5 and ros2, in [1e-14, 1)")->option_text("R");
  simulate->add_flag("--ros-names")->description("add odometry columns as nav_msgs/Odometry has them: pose_x, pose_y, pose_yaw,\n"
                                                 "pose_qz, pose_qw (world), twist_vx, twist_vy, twist_wz (body frame, REP-103)");

  CLI::App* plan = command_line::command(
      app, *help, "plan", "torques (minimum norm) and reactions along a trajectory (Borisov Sec. 4.2); --track closes the loop",
      "omnisim plan --model M --trajectory line-rotate|sine|F.csv [--set k=v,...] --t-end T --dt D\n"
      "                    [--duration S | --speed V] [--param k=v,...] [--weights tau_<wheel>=w,...]\n"
      "                    [--track [--init k=v,...]] [-o out.csv] [--plot out.png|svg] [--max-utilisation U]",
      "line-rotate: Borisov Eq. 4.6 (--set l0=1,psi0=6.2832); sine: Eq. 4.7 (--set R=0.1,l0=1); both take 1 s.\n"
      "F.csv: poses t, x, y, phi, smoothed and differentiated with a cubic smoothing spline (continuous\n"
      "acceleration; --set smooth=alpha, default 0 = interpolate).\n"
      "CSV: t, x, y, phi, xdot, ydot, phidot, xddot, yddot, phiddot, tau_<wheel>..., lambda_<wheel>...\n"
      "Any formalism: the torques are those that give the model itself the trajectory's accelerations (reactions:\n"
      "quasi only).\n"
      "On a sphere: --trajectory turn (--set psi0=6.2832,e1=0,e2=0,e3=1,gamma1=0,gamma2=0,gamma3=1: a turn by psi0\n"
      "about body axis e with Eq. 4.6's ramp, from the vertical gamma); the inputs, reactions, q and contact points.");
  model_options(plan);
  run_options(plan);
  plan->add_option("--trajectory", "the path: Borisov's Example 1 or 2, or a CSV of poses")->option_text("line-rotate|sine|F.csv");
  plan->add_option("--set", "the trajectory's values (and kp, kd with --track)")->option_text("k=v,...");
  plan->add_option("--duration", "run the same path in S seconds (torques ~ 1/S^2)")->option_text("S");
  plan->add_option("--speed", "run it at a mean speed of V m/s along the path")->option_text("V");
  plan->add_option("--weights", "minimise sum w_i tau_i^2 instead of sum tau_i^2 (default weight 1)")->option_text("tau_<wheel>=w,...");
  plan->add_flag("--track")->description("simulate the closed loop (computed torque + PD on the pose error, --set kp=25,kd=10)\n"
                                         "from --init; CSV: t, x, y, phi, v1, v2, omega, x_ref, y_ref, phi_ref, tau_..., lambda_...");
  plan->add_option("--init", "--track's start among x, y, phi, v1, v2, omega (default: the trajectory's start)")->option_text("k=v,...");
  plan->add_option("--max-utilisation", "run the same path slower where needed (ds/dt <= 1, as little extra time as possible)\n"
                                        "so that every wheel with mu keeps |F| / (mu N) <= U (quasi-velocity or Chaplygin models\n"
                                        "of plane vehicles); the new duration on stderr, rows every duration / round(duration / D).\n"
                                        "U unreachable even at vanishing speed: exit 2")->option_text("U");

  auto with_options = [](CLI::App* c, int (*fn)(const Options&)) { return [c, fn] { return fn(command_line::given(*c)); }; };
  run_of[eval] = with_options(eval, cmd_eval);
  run_of[simulate] = with_options(simulate, cmd_simulate);
  run_of[plan] = with_options(plan, cmd_plan);
  for (const command_line::Command& c : {add_fit_command(app, *help), add_slip_command(app, *help)}) run_of[c.app] = c.run;

  try {
    if (const auto done = command_line::parse(app, argc, argv)) return *done;
    if (version) return std::cout << "omnisim " << OMNIGEN_VERSION << "\n", 0;
    for (const auto& [c, fn] : run_of)
      if (c->parsed()) return fn();
    throw UserError("missing command (omnisim --help lists them)");
  } catch (const UserError& e) {  // messages quote file names, log headers and options: escaped for the terminal
    std::cerr << safe_text::for_terminal(e.report(command_line::program(app, argc, argv))) << "\n";
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const IntegrationError& e) {
    std::cerr << "omnisim: " << safe_text::for_terminal(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "omnisim: internal error: " << safe_text::for_terminal(e.what()) << "\n";
    return 1;
  }
}
