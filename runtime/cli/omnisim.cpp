// omnisim: evaluate and simulate generated models. Exit status: 0 success, 2 bad input, 1 internal failure.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bundled_models.hpp"
#include "omnigen/atomic_file.hpp"
#include "omnigen/integrate.hpp"
#include "omnigen/plan.hpp"
#include "omnigen/rosenbrock.hpp"

namespace {

using namespace omnigen;

const char* kUsage =
    "usage: omnisim <command> [options]\n"
    "\n"
    "commands:\n"
    "  list                                   the compiled-in models\n"
    "  eval --model M --state k=v,... [--input k=v,...] [--param k=v,...] [--json]\n"
    "                                         xdot, wheel rates, reactions and energy at one state\n"
    "  simulate --model M --t-end T --dt D [--init k=v,...] [--input k=v,...] [--param k=v,...]\n"
    "           [--method dopri5|rk4|ros2] [--rtol R] [-o out.csv]\n"
    "                                         CSV: t, the states, rate_<wheel>..., lambda_<wheel>...\n"
    "  plan --model M --trajectory line-rotate|sine [--set k=v,...] --t-end T --dt D [--param k=v,...] [-o out.csv]\n"
    "                                         torques (minimum norm) and reactions along Borisov Eq. 4.6\n"
    "                                         (line-rotate: l0, psi0) or Eq. 4.7 (sine: R, l0); CSV: t, x, y, phi,\n"
    "                                         their derivatives, tau_<wheel>..., lambda_<wheel>...\n"
    "  --version, --help\n"
    "\n"
    "M is a compiled-in model name (omnisim list). Names not given in --state/--init/--input are 0; parameters\n"
    "default to the spec's values.\n";

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::map<std::string, std::string> options(const std::vector<std::string>& argv, const std::vector<std::string>& flags) {
  std::map<std::string, std::string> o;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (std::find(flags.begin(), flags.end(), a) != flags.end()) {
      o[a].assign(1, '1');  // assign, not = "1": g++ 12 -Wrestrict false positive
      continue;
    }
    if (a.size() < 2 || a[0] != '-') throw BadInput("unexpected argument '" + a + "'");
    if (i + 1 >= argv.size()) throw BadInput("option " + a + " expects a value");
    o[a] = argv[++i];
  }
  return o;
}

void require_known(const std::map<std::string, std::string>& o, const std::vector<std::string>& known) {
  for (const auto& [k, v] : o)
    if (std::find(known.begin(), known.end(), k) == known.end()) throw BadInput("unknown option '" + k + "'");
}

double number(const std::string& s, const std::string& what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || s.empty() || !std::isfinite(v)) throw BadInput(what + ": expected a finite number, got '" + s + "'");
  return v;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

// "k=v,k=v" into values[index of k in names]; unknown names are an error that lists the valid ones.
void assign(const std::string& list, const std::vector<std::string>& names, std::vector<double>& values, const std::string& option) {
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw BadInput(option + ": expected name=value, got '" + item + "'");
    const std::string k = item.substr(0, eq);
    const auto it = std::find(names.begin(), names.end(), k);
    if (it == names.end()) throw BadInput(option + ": unknown name '" + k + "' (expected one of: " + join(names) + ")");
    values[static_cast<size_t>(it - names.begin())] = number(item.substr(eq + 1), option + " " + k);
  }
}

const AnyModel& find_model(const std::string& name) {
  std::vector<std::string> names;
  for (const auto& m : bundled_models()) {
    if (m.name == name) return m;
    names.push_back(m.name);
  }
  throw BadInput("unknown model '" + name + "' (compiled-in models: " + join(names) + "; spec paths are not supported yet)");
}

struct Setup {
  const AnyModel* model;
  std::vector<double> x, u, p, c;
};

Setup setup(const std::map<std::string, std::string>& o, const std::string& state_option) {
  if (!o.count("--model")) throw BadInput("missing --model");
  Setup s{&find_model(o.at("--model")), {}, {}, {}, {}};
  const AnyModel& m = *s.model;
  s.x.assign(static_cast<size_t>(m.nx), 0.0);
  s.u.assign(static_cast<size_t>(m.nu), 0.0);
  s.p = m.default_params;
  s.c.assign(static_cast<size_t>(m.nc) + 1, 0.0);
  if (o.count(state_option)) assign(o.at(state_option), m.state_names, s.x, state_option);
  if (o.count("--input")) assign(o.at("--input"), m.input_names, s.u, "--input");
  if (o.count("--param")) assign(o.at("--param"), m.param_names, s.p, "--param");
  m.prepare(s.p.data(), s.c.data());
  return s;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

int cmd_eval(const std::vector<std::string>& argv) {
  const auto o = options(argv, {"--json"});
  require_known(o, {"--model", "--state", "--input", "--param", "--json"});
  Setup s = setup(o, "--state");
  const AnyModel& m = *s.model;
  std::vector<double> f(static_cast<size_t>(m.nx)), r(static_cast<size_t>(m.nw)), l(static_cast<size_t>(m.nw)), e(1);
  m.rhs(s.x.data(), s.u.data(), s.c.data(), f.data());
  m.wheel_rates(s.x.data(), s.c.data(), r.data());
  m.reactions(s.x.data(), s.u.data(), s.c.data(), l.data());
  m.energy(s.x.data(), s.c.data(), e.data());
  auto object = [](const std::vector<std::string>& names, const std::string& prefix, const std::vector<double>& v) {
    std::string out = "{";
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::string("\"") + prefix + names[i] + "\": " + fmt(v[i]);
    return out + "}";
  };
  if (o.count("--json")) {
    std::cout << "{\"xdot\": " << object(m.state_names, "", f) << ", \"wheel_rates\": " << object(m.wheel_names, "rate_", r)
              << ", \"reactions\": " << object(m.wheel_names, "lambda_", l) << ", \"energy\": " << fmt(e[0]) << "}\n";
  } else {
    for (int i = 0; i < m.nx; ++i) std::cout << "d" << m.state_names[static_cast<size_t>(i)] << "/dt = " << fmt(f[static_cast<size_t>(i)]) << "\n";
    for (int i = 0; i < m.nw; ++i) std::cout << "rate_" << m.wheel_names[static_cast<size_t>(i)] << " = " << fmt(r[static_cast<size_t>(i)]) << "\n";
    for (int i = 0; i < m.nw; ++i) std::cout << "lambda_" << m.wheel_names[static_cast<size_t>(i)] << " = " << fmt(l[static_cast<size_t>(i)]) << "\n";
    std::cout << "energy = " << fmt(e[0]) << "\n";
  }
  return 0;
}

void write_atomically(const std::string& path, const std::string& text) {
  try {
    write_file_atomically(path, text);
  } catch (const std::runtime_error& e) {
    throw BadInput(std::string("-o: ") + e.what());
  }
}

int cmd_simulate(const std::vector<std::string>& argv) {
  const auto o = options(argv, {});
  require_known(o, {"--model", "--init", "--input", "--param", "--t-end", "--dt", "--method", "--rtol", "-o"});
  Setup s = setup(o, "--init");
  const AnyModel& m = *s.model;
  if (!o.count("--t-end") || !o.count("--dt")) throw BadInput("simulate expects --t-end T and --dt D");
  const double t_end = number(o.at("--t-end"), "--t-end"), dt = number(o.at("--dt"), "--dt");
  if (!(t_end > 0) || !(dt > 0) || dt > t_end) throw BadInput("expected 0 < --dt <= --t-end");
  if (t_end / dt > 1e8) throw BadInput("--t-end / --dt asks for more than 1e8 output rows");
  const std::string method = o.count("--method") ? o.at("--method") : "dopri5";
  if (method != "dopri5" && method != "rk4" && method != "ros2")
    throw BadInput("--method expects dopri5, rk4 or ros2, got '" + method + "'");
  const Rhs f = [&](double, const Vec& x, Vec& xdot) {
    xdot.resize(m.nx);
    m.rhs(x.data(), s.u.data(), s.c.data(), xdot.data());
  };
  const long rows = std::lround(t_end / dt);
  std::vector<double> times;
  for (long k = 0; k <= rows; ++k) times.push_back(static_cast<double>(k) * dt);
  std::vector<Vec> xs;
  const Vec x0 = Eigen::Map<const Vec>(s.x.data(), m.nx);
  if (method == "rk4") {
    xs.push_back(x0);
    for (long k = 1; k <= rows; ++k) xs.push_back(rk4(f, times[static_cast<size_t>(k - 1)], xs.back(), dt, 1));
  } else if (method == "ros2") {
    // Linearly implicit, with the generated Jacobian (row-major in the header).
    const Jacobian jac = [&](double, const Vec& x, Eigen::MatrixXd& J) {
      std::vector<double> Jr(static_cast<size_t>(m.nx * m.nx));
      m.jac_x(x.data(), s.u.data(), s.c.data(), Jr.data());
      for (int i = 0; i < m.nx; ++i)
        for (int j = 0; j < m.nx; ++j) J(i, j) = Jr[static_cast<size_t>(i * m.nx + j)];
    };
    Ros2Options opt;
    opt.rtol = opt.atol = o.count("--rtol") ? number(o.at("--rtol"), "--rtol") : 1e-8;
    xs = ros2(f, jac, 0, x0, times, opt);
  } else {
    Dopri5Options opt;
    opt.rtol = o.count("--rtol") ? number(o.at("--rtol"), "--rtol") : 1e-10;
    opt.atol = Vec::Constant(m.nx, opt.rtol);
    xs = dopri5(f, 0, x0, times, opt);
  }
  std::ostringstream csv;
  csv << "t";
  for (const auto& n : m.state_names) csv << "," << n;
  for (const auto& w : m.wheel_names) csv << ",rate_" << w;
  for (const auto& w : m.wheel_names) csv << ",lambda_" << w;
  csv << "\n";
  std::vector<double> r(static_cast<size_t>(m.nw)), l(static_cast<size_t>(m.nw));
  for (size_t k = 0; k < xs.size(); ++k) {
    m.wheel_rates(xs[k].data(), s.c.data(), r.data());
    m.reactions(xs[k].data(), s.u.data(), s.c.data(), l.data());
    csv << fmt(times[k]);
    for (int i = 0; i < m.nx; ++i) csv << "," << fmt(xs[k](i));
    for (double v : r) csv << "," << fmt(v);
    for (double v : l) csv << "," << fmt(v);
    csv << "\n";
  }
  if (o.count("-o")) write_atomically(o.at("-o"), csv.str());
  else std::cout << csv.str();
  return 0;
}

int cmd_plan(const std::vector<std::string>& argv) {
  const auto o = options(argv, {});
  require_known(o, {"--model", "--trajectory", "--set", "--param", "--t-end", "--dt", "-o"});
  Setup s = setup(o, "--no-state");
  const AnyModel& m = *s.model;
  if (m.nx != 6) throw BadInput("plan needs a quasi-velocity plane model");
  if (!o.count("--trajectory")) throw BadInput("plan expects --trajectory line-rotate|sine");
  if (!o.count("--t-end") || !o.count("--dt")) throw BadInput("plan expects --t-end T and --dt D");
  const double t_end = number(o.at("--t-end"), "--t-end"), dt = number(o.at("--dt"), "--dt");
  if (!(t_end > 0) || !(dt > 0) || dt > t_end) throw BadInput("expected 0 < --dt <= --t-end");
  if (t_end / dt > 1e8) throw BadInput("--t-end / --dt asks for more than 1e8 output rows");
  const std::string kind = o.at("--trajectory");
  PoseTrajectory traj;
  if (kind == "line-rotate") {
    std::vector<double> v = {1.0, 2 * 3.14159265358979323846};  // l0, psi0 (the paper's Example 1)
    if (o.count("--set")) assign(o.at("--set"), {"l0", "psi0"}, v, "--set");
    traj = line_rotate(v[0], v[1]);
  } else if (kind == "sine") {
    std::vector<double> v = {0.1, 1.0};  // R, l0 (Example 2)
    if (o.count("--set")) assign(o.at("--set"), {"R", "l0"}, v, "--set");
    if (!(v[1] > 0)) throw BadInput("--set l0: expected a positive period length");
    traj = sine(v[0], v[1]);
  } else {
    throw BadInput("--trajectory expects line-rotate or sine (CSV pose files are not supported yet), got '" + kind + "'");
  }
  const auto rows = plan(m, s.c, traj, t_end, dt);
  std::ostringstream csv;
  csv << "t,x,y,phi,xdot,ydot,phidot,xddot,yddot,phiddot";
  for (const auto& n : m.input_names) csv << "," << n;
  for (const auto& w : m.wheel_names) csv << ",lambda_" << w;
  csv << "\n";
  for (const auto& r : rows) {
    csv << fmt(r.t);
    for (double v : r.pose.p) csv << "," << fmt(v);
    for (double v : r.pose.v) csv << "," << fmt(v);
    for (double v : r.pose.a) csv << "," << fmt(v);
    for (double v : r.tau) csv << "," << fmt(v);
    for (double v : r.lambda) csv << "," << fmt(v);
    csv << "\n";
  }
  if (o.count("-o")) write_atomically(o.at("-o"), csv.str());
  else std::cout << csv.str();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty()) throw BadInput("missing command");
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "--help" || args[0] == "-h" || std::find(rest.begin(), rest.end(), "--help") != rest.end()) {
      std::cout << kUsage;
      return 0;
    }
    if (args[0] == "--version") {
      std::cout << "omnisim " << OMNIGEN_VERSION << "\n";
      return 0;
    }
    if (args[0] == "list") {
      for (const auto& m : bundled_models()) std::cout << m.name << " (" << m.formalism << ", " << m.nw << " wheels)\n";
      return 0;
    }
    if (args[0] == "eval") return cmd_eval(rest);
    if (args[0] == "simulate") return cmd_simulate(rest);
    if (args[0] == "plan") return cmd_plan(rest);
    throw BadInput("unknown command '" + args[0] + "'");
  } catch (const BadInput& e) {
    std::cerr << "omnisim: " << e.what() << "\n";
    return 2;
  } catch (const IntegrationError& e) {
    std::cerr << "omnisim: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "omnisim: internal error: " << e.what() << "\n";
    return 1;
  }
}
