// A project with a robot of its own, at run time: derive its model from the spec in-process (omnigen::generate,
// here with the certificate), load it through the model cache (derived, compiled, cached: nothing compiled by
// hand), simulate a run with the platform heavier than the spec says, and fit the mass and inertia back from the
// logged wheel angles (omnigen::fit: identify() and its report). Prints the report's text, then name value lines
// for ./check.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cache/model_cache.hpp"   // omnigen::core: load_spec_model
#include "generate.hpp"            // omnigen::core: generate
#include "omnigen/fit_report.hpp"  // omnigen::fit: identify, FitReport

namespace {

// A log of `seconds` at 100 Hz from rest under smooth torques: t, the torques and the wheel angles (RK4, 10
// substeps per sample, torques linear between samples as the fit assumes).
omnigen::FitLog simulate(const omnigen::AnyModel& m, const std::vector<double>& p, double seconds) {
  std::vector<double> c(static_cast<size_t>(m.nc) + 1), x(static_cast<size_t>(m.nx + m.nw), 0.0);
  m.prepare(p.data(), c.data());
  const double dt = 0.01, h = dt / 10;
  auto torque = [&](int i, double t) { return 0.2 * std::sin(2 * M_PI * (0.3 + 0.15 * i) * t + i) + 0.1 * std::cos(1.3 * t); };
  auto deriv = [&](const std::vector<double>& s, double t) {
    std::vector<double> d(s.size()), u(static_cast<size_t>(m.nu));
    const double k = std::floor(t / dt + 1e-9), a = t / dt - k;  // linear between the logged samples
    for (int i = 0; i < m.nu; ++i) u[static_cast<size_t>(i)] = (1 - a) * torque(i, k * dt) + a * torque(i, (k + 1) * dt);
    m.rhs(s.data(), u.data(), c.data(), d.data());
    m.wheel_rates(s.data(), c.data(), d.data() + m.nx);
    return d;
  };
  omnigen::FitLog log;
  log.file = "simulated.csv";
  for (int k = 0; k * dt <= seconds + 1e-9; ++k) {
    const double t = k * dt;
    log.t.push_back(t);
    for (int i = 0; i < m.nw; ++i) log.columns["angle_" + m.wheel_names[static_cast<size_t>(i)]].push_back(x[static_cast<size_t>(m.nx + i)]);
    for (int i = 0; i < m.nu; ++i) log.columns[m.input_names[static_cast<size_t>(i)]].push_back(torque(i, t));
    for (int q = 0; q < 10; ++q) {  // one classical RK4 step
      const double s = t + q * h;
      auto step = [&](const std::vector<double>& k, double f) {
        std::vector<double> y = x;
        for (size_t j = 0; j < y.size(); ++j) y[j] += f * h * k[j];
        return y;
      };
      const auto k1 = deriv(x, s), k2 = deriv(step(k1, 0.5), s + h / 2), k3 = deriv(step(k2, 0.5), s + h / 2),
                 k4 = deriv(step(k3, 1.0), s + h);
      for (size_t j = 0; j < x.size(); ++j) x[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
  }
  return log;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string spec_path = argc > 1 ? argv[1] : "my_robot.yaml";
  try {
    // The generator in-process: equations, header text and the certificate.
    omnigen::GenerateOptions gopt;
    gopt.certificate = true;
    const omnigen::Generated g = omnigen::generate(omnigen::parse_spec_file(spec_path), gopt);
    std::printf("model %s\nheader_bytes %zu\ncontrollable %d\n", g.name.c_str(), g.header.size(),
                g.certificate && g.certificate->controllable ? 1 : 0);

    // The model, compiled and cached, as a run-time table.
    const omnigen::AnyModel& m = omnigen::load_spec_model(spec_path);
    std::vector<double> truth = m.default_params;
    truth[static_cast<size_t>(m.param("m0"))] *= 1.3;
    truth[static_cast<size_t>(m.param("J0"))] *= 0.8;

    omnigen::FitRequest request;
    request.logs = {simulate(m, truth, 6.0)};
    request.free = {"m0", "J0"};
    request.reference = m.default_params;
    const omnigen::FitReport report = omnigen::identify(m, request);
    std::printf("%s", report.text().c_str());
    const omnigen::FitResult& r = report.result;
    std::printf("converged %d\n", r.converged ? 1 : 0);
    for (size_t k = 0; k < r.free.size(); ++k)
      std::printf("%s_true %.9g\n%s_fit %.9g\n", r.free[k].c_str(), truth[static_cast<size_t>(m.param(r.free[k]))],
                  r.free[k].c_str(), r.estimate[k]);
    return r.converged ? 0 : 1;
  } catch (const omnigen::UserError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
