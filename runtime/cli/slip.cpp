// omnisim slip --model M --log F.csv [--log ...] --map WHEELS.yaml --pose-map POSE.yaml [--json]
// Wheel slip per run: the same log read twice, through a mapping of the wheel angles (or rates) and through one of
// an external pose (a camera, motion capture). The body travel the wheels claim is the pose integrated from the
// no-slip kinematics (z = B^+ rates of the smoothed wheel signals, xdot = R(phi) v, phidot = omega, trapezoidal,
// from the logged pose's first heading); the travel the pose sees is its own net displacement. Reported per run:
// both displacements, both heading changes, and slip = 1 - pose travel / wheel travel.
#include "slip.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models.hpp"
#include "omnigen/fit.hpp"
#include "omnigen/fit_log_io.hpp"
#include "safe_text.hpp"

namespace {

using omnigen::UserError;

struct RunSlip {
  double wheel_travel = 0, pose_travel = 0, wheel_turn = 0, pose_turn = 0, duration = 0;
};

RunSlip run_slip(const omnigen::AnyModel& m, const omnigen::FitLog& wheels, const omnigen::FitLog& pose) {
  if (!pose.has("x") || !pose.has("y") || !pose.has("phi"))
    throw std::invalid_argument("log " + pose.file + " read through the pose mapping has no x, y and phi");
  if (!omnigen::has_all(wheels, "angle_", m.wheel_names) && !omnigen::has_all(wheels, "rate_", m.wheel_names))
    throw std::invalid_argument("log " + wheels.file + " read through the wheel mapping has neither all wheel angles nor all wheel rates");
  if (wheels.t != pose.t)
    throw std::invalid_argument("log " + wheels.file + ": the two mappings keep different rows (dropped or refused rows differ)");
  const omnigen::BodyKinematics k = omnigen::body_kinematics(m, m.default_params, wheels);
  const size_t n = wheels.size();
  // Unwrapped logged heading; the integration starts from its first value.
  std::vector<double> phi = pose.at("phi");
  for (size_t j = 1; j < n; ++j) phi[j] = phi[j - 1] + std::remainder(phi[j] - phi[j - 1], 2 * M_PI);
  double X = 0, Y = 0, P = phi[0];
  for (size_t j = 1; j < n; ++j) {
    const double h = wheels.t[j] - wheels.t[j - 1];
    const auto& a = k.z[j - 1];
    const auto& b = k.z[j];
    const double Pm = P + h * (a[2] + b[2]) / 4;  // heading at mid-step
    const double v1 = (a[0] + b[0]) / 2, v2 = (a[1] + b[1]) / 2;
    X += h * (std::cos(Pm) * v1 - std::sin(Pm) * v2);
    Y += h * (std::sin(Pm) * v1 + std::cos(Pm) * v2);
    P += h * (a[2] + b[2]) / 2;
  }
  RunSlip r;
  r.wheel_travel = std::hypot(X, Y);
  r.wheel_turn = P - phi[0];
  r.pose_travel = std::hypot(pose.at("x").back() - pose.at("x").front(), pose.at("y").back() - pose.at("y").front());
  r.pose_turn = phi.back() - phi.front();
  r.duration = wheels.t.back() - wheels.t.front();
  return r;
}

std::string num(double v, int digits = 4) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// The command line as given.
struct SlipFlags {
  std::string model, map_file, pose_file;
  std::vector<std::string> logs;
  bool json = false;
};

int run_command(const SlipFlags& flags) {
  try {
    const std::string &model = flags.model, &map_file = flags.map_file, &pose_file = flags.pose_file;
    const std::vector<std::string>& logs = flags.logs;
    const bool json = flags.json;
    if (model.empty() || logs.empty() || map_file.empty() || pose_file.empty())
      throw UserError("slip expects --model, at least one --log, --map and --pose-map");
    const omnigen::AnyModel& m = omnisim::model_named(model, "quasi");
    if (m.surface != "plane" || !m.wheel_rates) throw UserError("model '" + model + "' is not a vehicle on the plane");
    const omnigen::LogMapping wheel_map = omnigen::read_mapping(map_file, m), pose_map = omnigen::read_mapping(pose_file, m);
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    std::ostringstream o;
    o << "slip of " << m.name << ": wheel travel (no-slip kinematics of the wheel angles) against the logged pose\n";
    for (const auto& f : logs) {
      const RunSlip r = run_slip(m, omnigen::read_fit_log(f, m, &wheel_map), omnigen::read_fit_log(f, m, &pose_map));
      const double slip = r.wheel_travel > 0 ? 1 - r.pose_travel / r.wheel_travel : std::nan("");
      j.push_back({{"file", f}, {"duration", r.duration}, {"wheel_travel", r.wheel_travel}, {"pose_travel", r.pose_travel},
                   {"slip", slip}, {"wheel_turn", r.wheel_turn}, {"pose_turn", r.pose_turn}});
      o << "  " << f << ": wheels " << num(r.wheel_travel) << " m, pose " << num(r.pose_travel) << " m in " << num(r.duration, 3)
        << " s: slip " << num(100 * slip, 3) << " %; heading change wheels " << num(r.wheel_turn, 3) << " rad, pose "
        << num(r.pose_turn, 3) << " rad\n";
    }
    if (json) std::cout << j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
    else std::cout << omnigen::safe_text::for_terminal(o.str());
    return 0;
  } catch (const UserError& e) {  // the flags, a spec path, a log, a mapping: file:line:column when in a file
    std::cerr << omnigen::safe_text::for_terminal(e.report("omnisim slip")) << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "omnisim slip: error: " << omnigen::safe_text::for_terminal(e.what()) << "\n";
    return 2;
  }
}

}  // namespace

omnigen::command_line::Command add_slip_command(CLI::App& root, omnigen::command_line::Help& help) {
  CLI::App* c = omnigen::command_line::command(
      root, help, "slip", "per log, the body travel the wheels claim against an external pose (camera): slip in %",
      "omnisim slip --model M --log F.csv [--log F2.csv ...] --map WHEELS.yaml --pose-map POSE.yaml [--json]",
      "Per log: the body travel the wheels claim (the pose integrated from the wheel angles or rates through the\n"
      "no-slip kinematics of M at its spec parameters) against the travel of the logged pose read through\n"
      "POSE.yaml (x, y, phi: a camera, motion capture); slip = 1 - pose travel / wheel travel.");
  auto f = std::make_shared<SlipFlags>();
  c->add_option("--model", f->model, "a compiled-in model (omnisim list) or the path of a spec")->option_text("M");
  c->add_option("--log", f->logs, "a logged run (repeatable)")->option_text("F.csv")->allow_extra_args(false);
  c->add_option("--map", f->map_file, "the mapping that reads the wheel angles or rates")->option_text("WHEELS.yaml");
  c->add_option("--pose-map", f->pose_file, "the mapping that reads the external pose x, y, phi")->option_text("POSE.yaml");
  c->add_flag("--json", f->json, "one JSON array, an object per log");
  return {c, [f] { return run_command(*f); }};
}
