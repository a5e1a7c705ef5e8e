#include "generate.hpp"

#include <chrono>
#include <cstdlib>
#include <iostream>

#include "emit/chaplygin_model.hpp"
#include "emit/header.hpp"
#include "emit/plane_model.hpp"
#include "emit/sphere_model.hpp"
#include "formalism/chaplygin.hpp"

namespace omnigen {

const char* formalism_name(Formalism f) {
  switch (f) {
    case Formalism::quasi: return "quasi";
    case Formalism::chaplygin: return "chaplygin";
    case Formalism::pseudoinverse: return "pseudoinverse";
    case Formalism::pseudoinverse_nh: return "pseudoinverse_nh";
  }
  return "quasi";
}

std::optional<Formalism> parse_formalism(const std::string& name) {
  for (Formalism f : {Formalism::quasi, Formalism::chaplygin, Formalism::pseudoinverse, Formalism::pseudoinverse_nh})
    if (name == formalism_name(f)) return f;
  return std::nullopt;
}

Generated generate(const Spec& given, const GenerateOptions& options) {
  // OMNIGEN_TIMING=1 prints the time of each stage to stderr.
  const bool timing = std::getenv("OMNIGEN_TIMING") != nullptr;
  auto t0 = std::chrono::steady_clock::now();
  auto lap = [&](const char* stage) {
    const auto t1 = std::chrono::steady_clock::now();
    if (timing) std::cerr << "omnigen: " << stage << " " << std::chrono::duration<double, std::milli>(t1 - t0).count() << " ms\n";
    t0 = t1;
  };
  Spec spec = given;
  if (!options.name.empty()) spec.name = options.name;
  const std::string formalism = formalism_name(options.formalism);
  const bool sphere = spec.on_sphere();
  if (sphere && options.formalism != Formalism::quasi)
    throw UserError({spec.file, 0, 0}, "formalism",
                     formalism + ": a vehicle on a sphere has the quasi-velocity formalism only (SO(3), Borisov Eq. 5.2)");
  emit::EmitOptions opt;
  opt.fold = options.fold;
  opt.command = options.command;
  Generated g;
  g.name = spec.name;
  if (sphere) {
    // The sphere's model builder derives with its wheel geometry as prepared constants (a symbolic geometry
    // written out does not finish); the equations in the spec's own terms only where the certificate needs them.
    g.model = emit::build_sphere_model(spec, opt);
    lap("derive and build");
    if (options.certificate) {
      SphereEquations eq = derive_sphere(spec);
      g.sphere_certificate = make_sphere_certificate(spec, eq);
      g.equations = std::move(eq);
    } else {
      g.equations = SphereEquations{};
    }
  } else {
    PlaneEquations eq = derive_plane(spec);
    lap("derive");
    const std::vector<std::string> independent = options.independent.empty() ? spec.chaplygin_independent : options.independent;
    if (options.formalism == Formalism::quasi) {
      g.model = emit::build_plane_model(spec, eq, opt);
    } else {
      if (options.formalism == Formalism::chaplygin)
        for (size_t k : resolve_independent(spec, eq, independent)) g.independent.push_back(eq.vehicle.wheels[k].name);
      g.model = emit::build_chaplygin_model(spec, eq, formalism, independent, opt);
    }
    if (options.certificate) g.certificate = make_certificate(spec, eq, independent);
    g.equations = std::move(eq);
  }
  lap("routines");
  g.header = emit::print_header(g.model);
  lap("cse+print");
  return g;
}

}  // namespace omnigen
