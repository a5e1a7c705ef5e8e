#include "emit/header.hpp"

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "emit/cpp_printer.hpp"
#include "safe_text.hpp"
#include "emit/model_table_text.hpp"

namespace omnigen::emit {

namespace {

// Text from the spec or the command line inside a // comment: nothing in it may end the comment or extend it
// onto the next line. Controls (a newline ends the comment), display controls, bytes that are not UTF-8 and
// backslashes (a backslash at the end of a line splices the next line into the comment; GCC even with spaces
// after it) are written as \xHH or \u{HHHH}, and so is the second '?' of "??" (the trigraph ??/ is a backslash
// before C++17, and -Wall warns about one at a line's end in C++17). Everything else stays as written.
std::string comment_text(const std::string& s) {
  std::string out;
  char hex[16];
  for (size_t i = 0; i < s.size();) {
    char32_t cp = 0;
    const size_t n = safe_text::utf8_next(s, i, cp);
    if (n == 0 || cp == '\\' || (cp == '?' && !out.empty() && out.back() == '?')) {
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(s[i]));
      out += hex;
      ++i;
      continue;
    }
    if (safe_text::is_control(cp) || safe_text::is_display_control(cp)) {
      std::snprintf(hex, sizeof hex, cp < 0x80 ? "\\x%02x" : "\\u{%04x}", static_cast<unsigned>(cp));
      out += hex;
    } else {
      out.append(s, i, n);
    }
    i += n;
  }
  return out;
}

// Names become code (the namespace, the include guard) and string literals: the spec reader accepts identifiers
// only; this makes sure no other text is ever written there.
const std::string& identifier(const std::string& s) {
  bool ok = !s.empty() && !std::isdigit(static_cast<unsigned char>(s[0]));
  for (char c : s) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok) throw std::invalid_argument("print_header: '" + s + "' is not an identifier and cannot be written into a header");
  return s;
}

std::string quoted_list(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += std::string(i ? ", " : "") + "\"" + identifier(v[i]) + "\"";
  return s;
}

std::vector<std::string> names(const std::vector<Named>& v) {
  std::vector<std::string> n;
  for (const auto& x : v) n.push_back(x.name);
  return n;
}

std::string signature(const Routine& r) {
  std::string s = "void " + r.name + "(";
  for (size_t i = 0; i < r.arguments.size(); ++i)
    s += std::string(i ? ", " : "") + (r.arguments[i].output ? "T* " : "const T* ") + r.arguments[i].name + "[" +
         r.arguments[i].size + "]";
  return s + ")";
}

// The routine named `name`, or null.
const Routine* find_routine(const Model& m, const std::string& name) {
  if (name == "prepare") return &m.prepare;
  for (const auto& r : m.routines)
    if (r.name == name) return &r;
  return nullptr;
}

// The size of argument `arg` of routine `name` when it is a number ("3"), else 0.
int numeric_size(const Model& m, const std::string& name, const std::string& arg) {
  const Routine* r = find_routine(m, name);
  if (!r) return 0;
  for (const auto& a : r->arguments)
    if (a.name == arg && !a.size.empty() && a.size.find_first_not_of("0123456789") == std::string::npos)
      return std::stoi(a.size);
  return 0;
}

// Units go into string literals: they come from the unit table (runtime/omnigen/units.hpp) or the emitter, so
// they are printable ASCII; anything else (a quote, a backslash, a control) is refused, never written.
std::string units_list(const std::vector<Named>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) {
    for (char c : v[i].unit)
      if (c < 0x20 || c > 0x7e || c == '"' || c == '\\' || c == '?')
        throw std::invalid_argument("print_header: the unit '" + v[i].unit + "' cannot be written into a string literal");
    s += std::string(i ? ", " : "") + "\"" + v[i].unit + "\"";
  }
  return s;
}

// The routines of the model table, in the order of its function pointers (runtime/omnigen/model_table.h).
const std::vector<std::string> kTableRoutines = {
    "prepare",  "rhs",       "jac_x",     "rhs_jac_x",        "jac_u",            "jac_p",     "wheel_rates",    "body_velocity",
    "reactions", "energy",   "potential_energy", "integrals", "inverse_dynamics", "regressor", "base_parameters",
    "contact_forces", "normal_loads", "friction_coefficients"};

// After the namespace: the table's C definition, the model as a type (`model`, for code templated on the model and
// the scalar) and the table itself. Everything in it follows from the Model, so it is as deterministic as the rest.
void print_table(std::ostream& h, const Model& m) {
  const std::string ns = "::omnigen::models::" + m.name + "::";
  const bool regressor = find_routine(m, "regressor") != nullptr;  // then the namespace has ntheta, theta_names, ...
  h << "\n" << kModelTableDefinition;
  h << "\nnamespace omnigen::models::" << m.name << " {\n\n";
  h << "inline constexpr std::array<const char*, nx> state_units = {" << units_list(m.states) << "};\n";
  h << "inline constexpr std::array<const char*, nu> input_units = {" << units_list(m.inputs) << "};\n";
  h << "inline constexpr std::array<const char*, np> param_units = {" << units_list(m.params) << "};\n\n";
  h << "// The model as a type, for code templated on the model and the scalar type (omnigen::Prepared<model>, the\n"
       "// runtime's GeneratedModel concept, ceres::Jet): the sizes, names and routines above as static members.\n";
  h << "struct model {\n";
  std::vector<std::string> sizes = {"nx", "nu", "np", "nc", "nw"};
  if (regressor) sizes.insert(sizes.end(), {"ntheta", "nbase"});
  for (const auto& n : sizes) h << "  static constexpr int " << n << " = " << ns << n << ";\n";
  h << "  static constexpr const char* model_name = " << ns << "model_name;\n";
  h << "  static constexpr const char* formalism = " << ns << "formalism;\n";
  std::vector<std::string> arrays = {"state_names", "input_names", "param_names", "wheel_names", "default_params",
                                     "state_units", "input_units", "param_units"};
  if (regressor)
    for (const char* a : {"theta_names", "theta_index", "base_columns", "base_formulas"}) arrays.push_back(a);
  for (const auto& a : arrays) h << "  static constexpr const auto& " << a << " = " << ns << a << ";\n";
  std::vector<const Routine*> all = {&m.prepare};
  for (const auto& r : m.routines) all.push_back(&r);
  for (const Routine* r : all) {
    std::string params, args;
    for (size_t i = 0; i < r->arguments.size(); ++i) {
      params += std::string(i ? ", " : "") + (r->arguments[i].output ? "T* " : "const T* ") + r->arguments[i].name;
      args += std::string(i ? ", " : "") + r->arguments[i].name;
    }
    h << "  template <class T> static void " << r->name << "(" << params << ") { " << ns << r->name << "(" << args
      << "); }\n";
  }
  h << "};\n\n";
  h << "// This model's table (see omnigen_model_table_v1 above).\n";
  h << "inline constexpr omnigen_model_table_v1 table = {\n";
  h << "    OMNIGEN_MODEL_TABLE_VERSION, model_name, formalism, \"" << m.surface << "\", generator_version, spec_hash,\n";
  h << "    nx, nu, np, nc, nw, " << std::max(numeric_size(m, "inverse_dynamics", "zdot"), numeric_size(m, "regressor", "zdot"))
    << ", " << (regressor ? "ntheta, nbase" : "0, 0") << ", " << numeric_size(m, "integrals", "F") << ",\n";
  h << "    state_names.data(), state_units.data(), input_names.data(), input_units.data(), param_names.data(),\n"
       "    param_units.data(), default_params.data(), wheel_names.data(),\n";
  h << (regressor ? "    theta_names.data(), theta_index.data(), base_columns.data(), base_formulas.data(),\n"
                  : "    nullptr, nullptr, nullptr, nullptr,\n");
  for (size_t i = 0; i < kTableRoutines.size(); ++i)
    h << (i % 4 ? " " : "    ") << (find_routine(m, kTableRoutines[i]) ? "&" + kTableRoutines[i] + "<double>" : "nullptr")
      << (i + 1 < kTableRoutines.size() ? (i % 4 == 3 ? ",\n" : ",") : ",\n");
  // com_height has no meaning on a sphere (the centre of mass is a 3-D point of the body): 0 there.
  h << "    " << (find_routine(m, "normal_loads") && m.surface == "plane" ? "com_height_given ? 1 : 0" : "0") << ",\n";
  h << "    " << (find_routine(m, "contact_directions") ? "&contact_directions<double>" : "nullptr") << "};\n\n";
  h << "}  // namespace omnigen::models::" << m.name << "\n";
}

}  // namespace

std::string print_header(const Model& m) {
  std::ostringstream h;
  const std::string guard = "OMNIGEN_MODEL_" + identifier(m.name);
  identifier(m.formalism);
  identifier(std::string("h").append(m.spec_hash));  // hex digits
  h << "// " << m.name << ".hpp - generated by omnigen " << OMNIGEN_VERSION << "; do not edit.\n";
  h << "// Regenerate with: " << comment_text(m.command) << "\n";
  h << "// Spec: " << comment_text(m.spec_file) << " (content hash fnv1a64:" << m.spec_hash << "), formalism: " << m.formalism << "\n";
  h << "//\n// " << comment_text(m.summary) << "\n//\n";
  h << "// ABI (namespace omnigen::models::" << m.name << "). Every function is a template on the scalar type T\n"
       "// (double, float, ceres::Jet, ...), allocates nothing, throws nothing and keeps no state. Arrays are plain\n"
       "// pointers; matrices are row-major. Outputs may alias inputs (all inputs are read first).\n//\n";
  h << "//   nx = " << m.states.size() << " states, nu = " << m.inputs.size() << " inputs, np = " << m.params.size()
    << " parameters, nc = " << m.constants.size() << " prepared constants, nw = " << m.wheels.size() << " wheels\n//\n";
  h << "//   state x:\n";
  for (size_t i = 0; i < m.states.size(); ++i)
    h << "//     x[" << i << "] " << identifier(m.states[i].name) << " [" << comment_text(m.states[i].unit) << "] "
      << comment_text(m.states[i].description) << "\n";
  h << "//   input u:\n";
  for (size_t i = 0; i < m.inputs.size(); ++i)
    h << "//     u[" << i << "] " << identifier(m.inputs[i].name) << " [" << comment_text(m.inputs[i].unit) << "] "
      << comment_text(m.inputs[i].description) << "\n";
  h << "//   parameters p (defaults = the spec's values):\n";
  for (size_t i = 0; i < m.params.size(); ++i)
    h << "//     p[" << i << "] " << identifier(m.params[i].name) << " = " << m.param_values[i]
      << (m.params[i].unit.empty() ? std::string() : std::string(" [").append(comment_text(m.params[i].unit)).append("]"))
      << (m.params[i].description.empty() ? std::string() : std::string(" ").append(comment_text(m.params[i].description)))
      << "\n";  // append, not +: g++ 12 -Wrestrict false positive
  if (!m.folded.empty()) {
    h << "//   folded to constants:";
    for (const auto& f : m.folded) h << " " << comment_text(f);
    h << "\n";
  }
  h << "//\n//   Call prepare(p, c) once per parameter set, then the others with c:\n";
  h << "//     " << signature(m.prepare) << "\n";
  for (const auto& r : m.routines) h << "//     " << signature(r) << "\n//         " << comment_text(r.doc) << "\n";
  h << "\n#ifndef " << guard << "\n#define " << guard << "\n\n#include <array>\n#include <cmath>\n\n";
  h << "namespace omnigen::models::" << m.name << " {\n\n";
  h << "inline constexpr int nx = " << m.states.size() << ";\n";
  h << "inline constexpr int nu = " << m.inputs.size() << ";\n";
  h << "inline constexpr int np = " << m.params.size() << ";\n";
  h << "inline constexpr int nc = " << m.constants.size() << ";\n";
  h << "inline constexpr int nw = " << m.wheels.size() << ";\n";
  h << "inline constexpr const char* model_name = \"" << m.name << "\";\n";
  h << "inline constexpr const char* formalism = \"" << m.formalism << "\";\n";
  h << "inline constexpr const char* generator_version = \"" << OMNIGEN_VERSION << "\";\n";
  h << "inline constexpr const char* spec_hash = \"" << m.spec_hash << "\";\n";
  h << "inline constexpr std::array<const char*, nx> state_names = {" << quoted_list(names(m.states)) << "};\n";
  h << "inline constexpr std::array<const char*, nu> input_names = {" << quoted_list(names(m.inputs)) << "};\n";
  h << "inline constexpr std::array<const char*, np> param_names = {" << quoted_list(names(m.params)) << "};\n";
  h << "inline constexpr std::array<const char*, nw> wheel_names = {" << quoted_list(m.wheels) << "};\n";
  h << "inline constexpr std::array<double, np> default_params = {";
  for (size_t i = 0; i < m.param_values.size(); ++i) h << (i ? ", " : "") << m.param_values[i];
  h << "};\n";
  for (const auto& d : m.declarations) h << d << "\n";
  h << "\n";
  for (const Routine* r : [&] {
         std::vector<const Routine*> all = {&m.prepare};
         for (const auto& x : m.routines) all.push_back(&x);
         return all;
       }()) {
    h << "// " << comment_text(r->doc) << "\n";
    const auto t0 = std::chrono::steady_clock::now();
    h << print_routine(*r).code << "\n";
    if (std::getenv("OMNIGEN_TIMING"))
      std::cerr << "omnigen:   " << r->name << " "
                << std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() << " ms\n";
  }
  h << "}  // namespace omnigen::models::" << m.name << "\n";
  print_table(h, m);
  h << "\n#endif  // " << guard << "\n";
  return h.str();
}

}  // namespace omnigen::emit
