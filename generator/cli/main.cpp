// omnigen: derive, show and check the equations of motion of an omniwheel vehicle from its spec.
// Exit status: 0 success, 2 bad input (usage, spec), 1 internal failure.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/certificate.hpp"
#include "analysis/controllability.hpp"
#include "analysis/sphere_certificate.hpp"
#include "omnigen/atomic_file.hpp"
#include "cli/ring.hpp"
#include "cli/latex.hpp"
#include "cli/show.hpp"
#include "formalism/plane.hpp"
#include "formalism/sphere.hpp"
#include "safe_text.hpp"
#include "generate.hpp"
#include "spec/spec.hpp"
#include "command_line.hpp"

namespace {

using namespace omnigen;

// What a command was given: its positionals, and each option by name ("-o", "--json"; a flag as "1"), for the
// command's own checks (their texts are in docs/cli.md and the tests).
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  bool has(const std::string& flag) const { return options.count(flag) > 0; }
};

void write_atomically(const std::filesystem::path& path, const std::string& content) {
  try {
    write_file_atomically(path, content);
  } catch (const std::runtime_error& e) {
    throw UserError({path.string(), 0, 0}, "", e.what());
  }
}

// The spec read and validated, then its layout judged: not controllable is an error, or a warning when allowed.
Spec read_spec(const std::string& path, bool allow_uncontrollable) {
  Spec spec = parse_spec_file(path);
  check_controllable(spec, allow_uncontrollable);
  return spec;
}

int cmd_show(const Args& a) {
  if (a.positional.size() != 1) throw UserError("show expects one SPEC");
  const Spec spec = read_spec(a.positional[0], a.has("--allow-uncontrollable"));
  for (const auto& w : spec.warnings) std::cerr << "warning: " << safe_text::for_terminal(w) << "\n";
  if (a.has("--latex")) {  // a complete LaTeX document (amsmath)
    if (spec.on_sphere()) latex_sphere(std::cout, spec, derive_sphere(spec));
    else latex_plane(std::cout, spec, derive_plane(spec));
    return 0;
  }
  if (spec.on_sphere()) {  // I-hat, J-hat and the integrals
    std::cout << sphere_certificate_text(make_sphere_certificate(spec, derive_sphere(spec)));
    return 0;
  }
  show_plane(std::cout, spec, derive_plane(spec), false);
  return 0;
}

// --name NAME: it becomes code (a namespace) and a spec's `name:`, so an identifier or a usage error.
std::string identifier_option(const Args& a, const std::string& option) {
  const std::string& v = a.options.at(option);
  bool ok = !v.empty() && !std::isdigit(static_cast<unsigned char>(v[0]));
  for (char c : v) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok) throw UserError(option + " expects an identifier (letters, digits, _; not starting with a digit), got '" + v + "'");
  return v;
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s) {
    if (ch == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (ch != ' ') {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

int cmd_derive(const Args& a) {
  if (a.positional.size() != 1) throw UserError("derive expects one SPEC");
  if (!a.options.count("-o")) throw UserError("derive expects -o DIR");
  GenerateOptions opt;
  if (a.options.count("--formalism")) {
    const auto f = parse_formalism(a.options.at("--formalism"));
    if (!f) throw UserError("--formalism expects quasi, chaplygin, pseudoinverse or pseudoinverse_nh, got '" + a.options.at("--formalism") + "'");
    opt.formalism = *f;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Spec spec = read_spec(a.positional[0], a.has("--allow-uncontrollable"));
  if (std::getenv("OMNIGEN_TIMING"))
    std::cerr << "omnigen: parse " << std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() << " ms\n";
  for (const auto& w : spec.warnings) std::cerr << "warning: " << safe_text::for_terminal(w) << "\n";
  if (a.options.count("--name")) opt.name = identifier_option(a, "--name");  // namespace, guard, file name
  if (spec.on_sphere() && opt.formalism != Formalism::quasi)
    throw UserError("--formalism " + a.options.at("--formalism") + ": a vehicle on a sphere has the quasi-velocity formalism only (SO(3), Borisov Eq. 5.2)");
  if (a.options.count("--fold")) opt.fold = split_list(a.options.at("--fold"));
  if (a.options.count("--independent")) opt.independent = split_list(a.options.at("--independent"));
  // The banner names the command with the spec path as given, never a timestamp or an absolute temp path.
  opt.command = "omnigen derive " + a.positional[0] + " -o " + a.options.at("-o") +
                (opt.formalism == Formalism::quasi ? "" : std::string(" --formalism ") + formalism_name(opt.formalism)) +
                (a.options.count("--independent") ? " --independent " + a.options.at("--independent") : "") +
                (opt.fold.empty() ? "" : " --fold " + a.options.at("--fold")) +
                (a.options.count("--name") ? " --name " + opt.name : "");
  const Generated g = generate(spec, opt);
  if (opt.formalism == Formalism::chaplygin) {
    std::cerr << "omnigen: independent coordinates:";
    for (const auto& w : g.independent) std::cerr << " angle_" << w;
    std::cerr << (opt.independent.empty() && spec.chaplygin_independent.empty() ? " (automatic: best-conditioned constraint rows)\n" : "\n");
  }
  const std::filesystem::path dir = a.options.at("-o");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UserError({dir.string(), 0, 0}, "-o", "cannot create the output directory: " + ec.message());
  const std::filesystem::path out = dir / (g.name + ".hpp");
  write_atomically(out, g.header);
  std::cout << out.string() << "\n";
  return 0;
}

int cmd_check(const Args& a) {
  if (a.positional.size() != 1) throw UserError("check expects one SPEC");
  const std::string formulas = a.options.count("--formulas") ? a.options.at("--formulas") : "auto";
  if (formulas != "auto" && formulas != "symbolic" && formulas != "numeric")
    throw UserError("--formulas expects auto, symbolic or numeric, got '" + formulas + "'");
  // Uncontrollable layouts are reported, not refused.
  const Spec spec = read_spec(a.positional[0], true);
  if (spec.on_sphere()) {
    for (const auto& w : spec.warnings) std::cerr << "warning: " << safe_text::for_terminal(w) << "\n";
    const SphereCertificate c = make_sphere_certificate(spec, derive_sphere(spec));
    std::cout << (a.has("--json") ? sphere_certificate_json(c) : sphere_certificate_text(c));
    return 0;
  }
  const PlaneEquations eq = derive_plane(spec);
  std::vector<std::string> independent = spec.chaplygin_independent;
  if (a.options.count("--independent")) independent = split_list(a.options.at("--independent"));
  const Certificate c = make_certificate(spec, eq, independent,
                                         formulas == "symbolic" ? FormulaMode::symbolic
                                         : formulas == "numeric" ? FormulaMode::numeric
                                                                 : FormulaMode::automatic);
  if (a.has("--json"))  // the text has them in place
    for (const auto& w : c.warnings) std::cerr << "warning: " << w << "\n";
  std::cout << (a.has("--json") ? certificate_json(c) : certificate_text(c));
  return 0;
}

int cmd_ring(const Args& a) {
  if (!a.positional.empty() || !a.options.count("--wheels")) throw UserError("ring expects --wheels N");
  int n = 0;
  try {
    size_t used = 0;
    n = std::stoi(a.options.at("--wheels"), &used);
    if (used != a.options.at("--wheels").size()) n = 0;
  } catch (const std::exception&) {
    n = 0;
  }
  if (n < 3 || n > 1024) throw UserError("--wheels expects a whole number from 3 to 1024");
  const std::string name = a.options.count("--name") ? identifier_option(a, "--name") : "ring" + std::to_string(n);
  const std::string text = ring_spec(n, name);
  if (a.options.count("-o")) write_atomically(a.options.at("-o"), text);
  else std::cout << text;
  return 0;
}

// The command line: one subcommand, its options declared once (with their help), parsed by CLI11.
int run(int argc, char** argv) {
  CLI::App app("derive, show and check the equations of motion of an omniwheel vehicle from its spec", "omnigen");
  auto help = command_line::setup(app);
  help->synopsis(&app, "omnigen <command> [options]     (omnigen <command> --help for its options)");
  bool version = false;
  app.add_flag("--version", version, "print the generator version");
  std::map<const CLI::App*, Args> args;
  std::map<const CLI::App*, int (*)(const Args&)> run_of;
  auto add = [&](const std::string& name, const std::string& summary, const std::string& synopsis, int (*fn)(const Args&),
                 const std::string& footer = "") {
    CLI::App* c = command_line::command(app, *help, name, summary, synopsis, footer);
    run_of[c] = fn;
    return c;
  };
  std::map<const CLI::App*, std::string> spec_of;
  auto spec = [&](CLI::App* c) { c->add_option("SPEC", spec_of[c], "the spec (YAML: docs/spec-errors.md lists what it may not be)")->type_name(""); };

  CLI::App* derive = add("derive", "derive the equations of SPEC and write the C++ header DIR/<name>.hpp",
                         "omnigen derive SPEC -o DIR [--formalism quasi|chaplygin|pseudoinverse|pseudoinverse_nh]\n"
                         "                      [--independent w1,w2,w3] [--fold p1,p2,...|all] [--name NAME] [--allow-uncontrollable]",
                         cmd_derive);
  spec(derive);
  derive->add_option("-o", "the folder the header goes to (created if missing)")->option_text("DIR");
  derive->add_option("--formalism", "quasi (quasi-velocities, default), chaplygin, pseudoinverse or pseudoinverse_nh")->option_text("F");
  derive->add_option("--independent", "Chaplygin's independent wheels (default: the spec's, else automatic)")->option_text("w1,w2,w3");
  derive->add_option("--fold", "turn the named parameters (or all) into numeric constants")->option_text("p1,p2,...|all");
  derive->add_option("--name", "override the model (namespace, file) name")->option_text("NAME");
  derive->add_flag("--allow-uncontrollable")->description("derive a layout whose torques do not drive every body motion (a warning, not an error)");

  CLI::App* show = add("show", "print the derived equations (S, X0, G, B, reactions, energy; Chaplygin's form)",
                       "omnigen show SPEC [--latex] [--allow-uncontrollable]", cmd_show);
  spec(show);
  show->add_flag("--latex")->description("a complete LaTeX document (amsmath) instead of text");
  show->add_flag("--allow-uncontrollable")->description("show a layout whose torques do not drive every body motion");

  CLI::App* check = add("check", "the certificate: which constraints are integrable, brackets, ranks, controllability, integrals",
                        "omnigen check SPEC [--json] [--independent w1,w2,w3] [--formulas auto|symbolic|numeric]", cmd_check,
                        "The certificate (docs/certificate.md): integrable and nonholonomic constraints, brackets, ranks,\n"
                        "controllability, free-motion integrals (Borisov Sec. 3). An uncontrollable layout is reported, not refused.");
  spec(check);
  check->add_flag("--json")->description("the certificate as one JSON object");
  check->add_option("--independent", "Chaplygin's independent wheels for the certificate's Chaplygin part")->option_text("w1,w2,w3");
  check->add_option("--formulas", "exact in the parameters (symbolic) or at the values (numeric); auto: symbolic\n"
                                  "where they stay small (default)")->option_text("auto|symbolic|numeric");

  CLI::App* ring = add("ring", "write a spec of N omniwheels evenly spaced on a ring (scaling tests)",
                       "omnigen ring --wheels N [-o FILE] [--name NAME]", cmd_ring);
  ring->add_option("--wheels", "the number of wheels, 3 to 1024")->option_text("N");
  ring->add_option("-o", "write the spec to FILE (default: stdout)")->option_text("FILE");
  ring->add_option("--name", "the spec's name (default ring<N>)")->option_text("NAME");

  app.footer("Exit status: 0 success, 2 bad input (the command line, a spec: file:line:column), 1 internal failure.");

  try {
    if (argc > 1 && std::string(argv[1]) == "help") return std::cout << app.help(), 0;
    if (const auto done = command_line::parse(app, argc, argv)) return *done;
    if (version) return std::cout << "omnigen " << OMNIGEN_VERSION << "\n", 0;
    for (const auto& [c, fn] : run_of)
      if (c->parsed()) {
        Args& a = args[c];
        if (const CLI::Option* s = c->get_option_no_throw("SPEC"); s && s->count()) a.positional = {spec_of[c]};
        a.options = command_line::given(*c);
        return fn(a);
      }
    throw UserError("missing command (omnigen --help lists them)");
  } catch (const UserError& e) {  // messages quote file names and spec text: escaped for the terminal
    std::cerr << safe_text::for_terminal(e.report(command_line::program(app, argc, argv))) << "\n";
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "omnigen: internal error: " << safe_text::for_terminal(e.what()) << "\n";
    return 1;
  }
}
