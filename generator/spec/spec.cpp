#include "spec/spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "spec/fields.hpp"
#include "spec/sphere_spec.hpp"
#include "symbolic/symbols.hpp"

namespace omnigen {

using GiNaC::ex;
using namespace spec_detail;

namespace {

// ---------------------------------------------------------------------------------------------------------------
// Small helpers

// Rewrites decimal literals as exact rationals and "<number>deg" as radians, so that "0.35" stays 7/20 and
// "45deg" becomes Pi/4 in the symbolic derivation.
// Bounds on what an expression may ask of exact arithmetic, checked on the text before GiNaC sees it: an
// exact 10^(10^10), 1e999999999 or zeta(1e6) would hang or exhaust memory (regression inputs: tests/data/fuzz/).
// Returns an empty string when the text is acceptable, else what is wrong and what was expected.
std::string expression_limits(const std::string& s) {
  static const std::vector<std::string> kFunctions = {"sqrt", "sin", "cos", "tan", "asin", "acos", "atan"};
  auto ident_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  for (size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < s.size() && ident_char(s[j])) ++j;
      const std::string name = s.substr(i, j - i);
      size_t k = j;
      while (k < s.size() && s[k] == ' ') ++k;
      if (k < s.size() && s[k] == '(') {
        if (std::find(kFunctions.begin(), kFunctions.end(), name) == kFunctions.end())
          return "unknown function '" + name + "' (expected one of sqrt, sin, cos, tan, asin, acos, atan)";
        // GiNaC 1.8's parser dereferences null on a known function with no argument (sqrt(), sin( )).
        size_t m = k + 1;
        while (m < s.size() && s[m] == ' ') ++m;
        if (m < s.size() && s[m] == ')') {
          std::string msg = "function '";
          msg.append(name).append("' without an argument (expected one: ").append(name).append("(x))");
          return msg;
        }
      }
      i = j;
    } else if (digit(c) || (c == '.' && i + 1 < s.size() && digit(s[i + 1]))) {
      size_t digits = 0, j = i;
      while (j < s.size() && (digit(s[j]) || s[j] == '.')) digits += digit(s[j++]) ? 1 : 0;
      long exponent = 0;
      if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
        size_t k = j + 1;
        if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
        const size_t first = k;
        while (k < s.size() && digit(s[k])) ++k;
        if (k > first) {
          exponent = k - first > 6 ? 1000000 : std::stol(s.substr(first, k - first));  // magnitude: 1e-999 too
          j = k;
        }
      }
      if (digits > 100 || exponent > 300)
        return "number '" + s.substr(i, std::min<size_t>(j - i, 40)) + (j - i > 40 ? "..." : "") +
               "' out of range (expected at most 100 digits and a decimal exponent of at most 300)";
      i = j;
    } else if (c == '^') {
      // The exponent: a plain number of magnitude at most 64, optionally signed, a fraction, in parentheses.
      size_t j = i + 1;
      while (j < s.size() && s[j] == ' ') ++j;
      const bool paren = j < s.size() && s[j] == '(';
      if (paren) ++j;
      while (j < s.size() && (s[j] == ' ' || s[j] == '+' || s[j] == '-')) ++j;
      const size_t first = j;
      while (j < s.size() && (digit(s[j]) || s[j] == '.' || s[j] == '/' || s[j] == ' ')) ++j;
      const std::string number = s.substr(first, j - first);
      const bool closed = !paren || (j < s.size() && s[j] == ')');
      double value = 0;
      try {
        value = number.empty() ? 1e9 : std::stod(number);
      } catch (const std::exception&) {
        value = 1e9;
      }
      if (!closed || value > 64 || (j < s.size() && !paren && (s[j] == 'e' || s[j] == 'E' || s[j] == '^')))
        return "exponent not allowed (expected a number from -64 to 64: x^2, x^(-1), x^(1/2))";
      // (a^b)^c: nested powers multiply the exponents.
      size_t k = i;
      while (k > 0 && s[k - 1] == ' ') --k;
      if (k > 0 && s[k - 1] == ')') {
        int depth = 0;
        for (size_t m = k; m-- > 0;) {
          if (s[m] == ')') ++depth;
          if (s[m] == '(' && --depth == 0) {
            if (s.substr(m, k - m).find('^') != std::string::npos) return "power of a power (expected one power: write (a^2)^3 as a^6)";
            break;
          }
        }
      }
      i = paren ? j + 1 : j;
    } else {
      ++i;
    }
  }
  return "";
}

std::string exact_literals(const std::string& s) {
  std::string out;
  size_t i = 0;
  auto ident_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  while (i < s.size()) {
    const char c = s[i];
    const bool starts_number = (std::isdigit(static_cast<unsigned char>(c)) ||
                                (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) &&
                               (i == 0 || !ident_char(s[i - 1]));
    if (!starts_number) {
      out += c;
      ++i;
      continue;
    }
    std::string digits;  // mantissa without the point
    long exponent = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) digits += s[i++];
    if (i < s.size() && s[i] == '.') {
      ++i;
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
        digits += s[i++];
        --exponent;
      }
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
      size_t j = i + 1;
      if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
      if (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) {
        const long e = std::stol(s.substr(i + 1));
        i = j;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
        exponent += e;
      }
    }
    digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() ? digits.size() - 1 : 0));
    if (digits.empty()) digits = "0";
    std::string lit = exponent >= 0 ? digits + std::string(static_cast<size_t>(exponent), '0')
                                    : digits + "/1" + std::string(static_cast<size_t>(-exponent), '0');
    size_t j = i;
    while (j < s.size() && s[j] == ' ') ++j;
    if (s.compare(j, 3, "deg") == 0 && (j + 3 == s.size() || !ident_char(s[j + 3]))) {
      lit = lit + "*Pi/180";
      i = j + 3;
    }
    out += "(" + lit + ")";
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------------------
// The reader: walks the YAML tree, checks keys and types, builds the Spec.

// A wheel's name and centre, for the checks on where the wheels stand.
struct WheelCentre {
  std::string name;
  double x, y;
};

class Reader : public FieldReader {
 public:
  explicit Reader(std::string file) : FieldReader(std::move(file)) {}

  Spec read(const std::string& text) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw UserError({file_, e.mark.line + 1, e.mark.column + 1}, "", "YAML syntax error: " + e.msg);
    }
    Spec spec;
    spec.file = file_;
    spec.text = text;
    if (!root.IsMap()) throw UserError(pos_of(root, file_), "", "expected a mapping with keys name, surface, parameters, platform, wheels");
    read_surface(root, spec);
    if (spec.on_sphere()) {  // its own keys, reader and validation (sphere_spec.cpp)
      read_sphere_spec(*this, root, spec, [&] { read_parameters(root, spec); });
      spec.warnings.insert(spec.warnings.begin(), warnings_.begin(), warnings_.end());
      return spec;
    }
    check_keys(root, "", {"name", "surface", "parameters", "platform", "wheels", "description", "chaplygin"});
    spec.name = string_field(required(root, "name", ""), "name");
    if (!is_identifier(spec.name))
      throw UserError(pos_of(root["name"], file_), "name", "expected an identifier (letters, digits, _), got '" + spec.name + "'");
    read_parameters(root, spec);
    read_plane_surface(root, spec);
    read_platform(required(root, "platform", ""), spec);
    read_wheels(required(root, "wheels", ""), spec);
    if (root["chaplygin"]) read_chaplygin(root["chaplygin"], spec);
    spec.warnings = warnings_;
    validate(spec);
    return spec;
  }

 private:
  void read_surface(const YAML::Node& root, Spec& spec) const {
    spec.surface = PlaneSurface{};
    if (!root["surface"]) return;
    const YAML::Node s = root["surface"];
    if (s.IsMap() && s["sphere"]) {
      spec.surface = SphereSpec{};
      return;
    }
    if (s.IsMap() && s["plane"]) return;  // {plane: {gravity: g}}: read after the parameters
    if (!s.IsScalar()) fail(s, "surface", "expected 'plane', {plane: {gravity: g}} or {sphere: {radius: R, side: inside|outside}}");
    if (s.Scalar() == "sphere") fail(s, "surface", "expected {sphere: {radius: R, side: inside|outside}}: the sphere needs its radius and side");
    if (s.Scalar() != "plane") fail(s, "surface", "expected 'plane' or {sphere: {...}}, got '" + s.Scalar() + "'");
  }

  // surface: plane (gravity 9.81) or {plane: {gravity: g}}; g enters only the normal loads (docs/contact.md).
  void read_plane_surface(const YAML::Node& root, Spec& spec) const {
    spec.gravity = {GiNaC::numeric(981, 100), pos_of(root, file_), "surface.plane.gravity"};
    const YAML::Node s = root["surface"];
    if (!s || !s.IsMap()) return;
    check_keys(s, "surface", {"plane"});
    const YAML::Node p = s["plane"];
    if (p.IsNull()) return;
    if (!p.IsMap()) fail(p, "surface.plane", "expected a mapping with key gravity");
    check_keys(p, "surface.plane", {"gravity"});
    if (p["gravity"]) spec.gravity = quantity(p["gravity"], "surface.plane.gravity");
    require_sign(spec.gravity, true);
  }

  void read_parameters(const YAML::Node& root, Spec& spec) {
    if (!root["parameters"]) return;
    const YAML::Node ps = root["parameters"];
    if (ps.IsNull()) return;
    if (!ps.IsMap()) fail(ps, "parameters", "expected a mapping name: value");
    std::set<std::string> seen;
    for (auto it = ps.begin(); it != ps.end(); ++it) {
      Parameter p;
      p.name = it->first.Scalar();
      p.pos = pos_of(it->first, file_);
      const std::string field = "parameters." + p.name;
      if (!seen.insert(p.name).second) fail(it->first, field, "duplicate parameter name '" + p.name + "'");
      if (!is_identifier(p.name)) fail(it->first, field, "expected an identifier as parameter name (letters, digits, _)");
      if (is_reserved_name(p.name)) fail(it->first, field, "'" + p.name + "' is reserved (a state, input, constant or function name); rename the parameter");
      YAML::Node v = it->second;
      std::optional<YAML::Node> unit_node;  // (a default YAML::Node converts to true: not a flag)
      if (v.IsMap()) {
        check_keys(v, field, {"value", "unit", "description"});
        if (v["unit"]) unit_node = v["unit"];
        if (v["description"]) p.description = string_field(v["description"], field + ".description");
        v = required(v, "value", field);
      }
      // A parameter's value is a number or an expression of constants, not of other parameters.
      p.value = parse_spec_expression(v.IsScalar() ? v.Scalar() : "", {}, pos_of(v, file_), field);
      if (!v.IsScalar()) fail(v, field, "expected a number");
      if (!GiNaC::is_a<GiNaC::numeric>(GiNaC::evalf(p.value)))
        fail(v, field, "expected a number (a parameter's value may not refer to other parameters)");
      if (unit_node) convert_to_si(*unit_node, field, p);
      spec.parameters.push_back(p);
      known_.push_back(p.name);
      values_[sym(p.name)] = p.value;
    }
  }

  // A unit must be one of the table's (runtime/omnigen/units.hpp); the value becomes SI, exactly (47.5 mm is
  // 19/400 m), and the parameter remembers its dimension for the field checks.
  void convert_to_si(const YAML::Node& unit_node, const std::string& field, Parameter& p) {
    const std::string text = string_field(unit_node, field + ".unit");
    std::string why;
    const auto unit = units::parse(text, &why);
    if (!unit)
      fail(unit_node, field + ".unit", "unknown unit '" + text + "': " + why + " (a unit is a product of m, g, s, min, h, A, "
           "rad, deg, rev, rpm, Hz, N, Nm, J, W, V, Ohm with prefixes n u m c k M, exponents ^-4..^4 and '/', e.g. "
           "'kg m^2', 'g cm^2', 'N m s', 'mN m', 'N m/A', 'V s/rad', 'm/s^2')");
    p.has_dimension = true;
    p.dimension = unit->dim;
    parameter_units_[p.name] = {unit->dim, text};
    p.unit = text;
    if (unit->scale.is_one()) return;
    std::ostringstream given;
    given.precision(17);
    given << GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(p.value)).to_double() << " " << text;
    p.given = given.str();
    const units::Scale& s = unit->scale;
    p.value = p.value * GiNaC::numeric(s.num) / GiNaC::numeric(s.den) * GiNaC::pow(10, s.pow10) * GiNaC::pow(GiNaC::Pi, s.pow_pi);
    p.unit = units::si_name(unit->dim);
  }

  void read_platform(const YAML::Node& n, Spec& spec) const {
    if (!n.IsMap()) fail(n, "platform", "expected a mapping with keys mass, inertia, com, com_height, friction");
    check_keys(n, "platform", {"mass", "inertia", "com", "com_height", "friction"});
    spec.platform.com_height_given = static_cast<bool>(n["com_height"]);
    spec.platform.com_height = optional_quantity(n, "com_height", "platform", 0);
    spec.platform.mass = quantity(required(n, "mass", "platform"), "platform.mass");
    spec.platform.inertia = quantity(required(n, "inertia", "platform"), "platform.inertia");
    if (n["com"]) {
      auto [cx, cy] = vector2(n["com"], "platform.com");
      spec.platform.com_x = cx;
      spec.platform.com_y = cy;
    } else {
      spec.platform.com_x = {ex(0), pos_of(n, file_), "platform.com[0]"};
      spec.platform.com_y = {ex(0), pos_of(n, file_), "platform.com[1]"};
    }
    spec.platform.friction = read_body_friction(n, "platform");
  }

  void read_wheels(const YAML::Node& n, Spec& spec) const {
    if (!n.IsSequence()) fail(n, "wheels", "expected a list of wheels");
    spec.wheels_pos = pos_of(n, file_);
    std::set<std::string> names;
    for (size_t i = 0; i < n.size(); ++i) {
      const YAML::Node w = n[i];
      const std::string where = "wheels[" + std::to_string(i) + "]";
      if (!w.IsMap()) fail(w, where, "expected a mapping with keys name, position, drive_angle, roller_angle, radius, ...");
      check_keys(w, where, {"name", "position", "drive_angle", "axle", "roller_angle", "roller_axis", "radius", "mass",
                            "inertia_axial", "inertia_diametral", "friction", "actuator", "mu"});
      WheelSpec ws;
      ws.pos = pos_of(w, file_);
      ws.name = string_field(required(w, "name", where), where + ".name");
      if (!is_identifier(ws.name)) fail(w["name"], where + ".name", "expected an identifier (letters, digits, _)");
      if (!names.insert(ws.name).second) fail(w["name"], where + ".name", "duplicate wheel name '" + ws.name + "'");
      auto [x, y] = vector2(required(w, "position", where), where + ".position");
      ws.x = x;
      ws.y = y;
      read_directions(w, where, ws);
      ws.radius = quantity(required(w, "radius", where), where + ".radius");
      ws.mass = optional_quantity(w, "mass", where, 0);
      ws.inertia_axial = quantity(required(w, "inertia_axial", where), where + ".inertia_axial");
      ws.inertia_diametral = optional_quantity(w, "inertia_diametral", where, 0);
      ws.mu_given = static_cast<bool>(w["mu"]);
      ws.mu = optional_quantity(w, "mu", where, 0);
      ws.friction = read_friction(w, where);
      ws.actuator = read_actuator(w, where);
      spec.wheels.push_back(ws);
    }
  }

  // chaplygin: {independent: [w1, w2, w3]}: the wheel angles used as independent coordinates.
  void read_chaplygin(const YAML::Node& n, Spec& spec) const {
    if (!n.IsMap()) fail(n, "chaplygin", "expected a mapping with key independent");
    check_keys(n, "chaplygin", {"independent"});
    const YAML::Node ind = required(n, "independent", "chaplygin");
    if (!ind.IsSequence() || ind.size() != 3) fail(ind, "chaplygin.independent", "expected a list of three wheel names");
    for (size_t i = 0; i < ind.size(); ++i) {
      const std::string w = string_field(ind[i], "chaplygin.independent");
      bool known = false;
      for (const auto& ws : spec.wheels) known = known || ws.name == w;
      if (!known) fail(ind[i], "chaplygin.independent", "unknown wheel '" + w + "'");
      spec.chaplygin_independent.push_back(w);
    }
  }

  // drive_angle | axle gives tau_i; roller_angle | roller_axis gives a_i. Vectors are normalised.
  void read_directions(const YAML::Node& w, const std::string& where, WheelSpec& ws) const {
    if (w["drive_angle"] && w["axle"]) fail(w["axle"], where + ".axle", "give either drive_angle or axle, not both");
    if (w["roller_angle"] && w["roller_axis"]) fail(w["roller_axis"], where + ".roller_axis", "give either roller_angle or roller_axis, not both");
    if (w["drive_angle"]) {
      const ex beta = expression(w["drive_angle"], where + ".drive_angle");
      ws.drive_x = GiNaC::cos(beta);
      ws.drive_y = GiNaC::sin(beta);
    } else if (w["axle"]) {
      auto [nx, ny] = vector2(w["axle"], where + ".axle");
      const ex len = unit_length(nx, ny, w["axle"], where + ".axle");
      // n = e_z x tau  <=>  tau = n x e_z = (n_y, -n_x)
      ws.drive_x = ny.value / len;
      ws.drive_y = -nx.value / len;
    } else {
      fail(w, where + ".drive_angle", "missing required field 'drive_angle' (or 'axle') in " + where);
    }
    const ex nx = -ws.drive_y, ny = ws.drive_x;
    if (w["roller_axis"]) {
      auto [ax, ay] = vector2(w["roller_axis"], where + ".roller_axis");
      const ex len = unit_length(ax, ay, w["roller_axis"], where + ".roller_axis");
      ws.roller_x = ax.value / len;
      ws.roller_y = ay.value / len;
      ws.cos_gamma = GiNaC::normal(ws.roller_x * ws.drive_x + ws.roller_y * ws.drive_y);
      ws.sin_gamma = GiNaC::normal(ws.roller_x * nx + ws.roller_y * ny);
    } else {
      const ex gamma = w["roller_angle"] ? expression(w["roller_angle"], where + ".roller_angle") : ex(0);
      ws.cos_gamma = GiNaC::cos(gamma);
      ws.sin_gamma = GiNaC::sin(gamma);
      ws.roller_x = ws.cos_gamma * ws.drive_x + ws.sin_gamma * nx;
      ws.roller_y = ws.cos_gamma * ws.drive_y + ws.sin_gamma * ny;
    }
    const YAML::Node where_gamma = w["roller_axis"] ? w["roller_axis"] : w["roller_angle"] ? w["roller_angle"] : w;
    if (std::abs(number(ws.cos_gamma, pos_of(where_gamma, file_), where)) < 1e-12)
      fail(where_gamma, where + (w["roller_axis"] ? ".roller_axis" : ".roller_angle"),
           "the roller axis is perpendicular to the drive direction (roller_angle = +-90deg, cos gamma = 0): the wheel "
           "cannot drive and its rolling constraint degenerates; expected |roller_angle| < 90deg");
  }

  // The wheel centres must span the plane (not all on one line) for the normal loads: otherwise the platform tips
  // over the line and the three balance equations of the loads (docs/contact.md) have no solution.
  static bool stands(const std::vector<WheelCentre>& geo) {
    if (geo.size() < 3) return false;
    double mx = 0, my = 0;
    for (const auto& g : geo) mx += g.x / static_cast<double>(geo.size()), my += g.y / static_cast<double>(geo.size());
    double sxx = 0, sxy = 0, syy = 0;
    for (const auto& g : geo) {
      sxx += (g.x - mx) * (g.x - mx);
      sxy += (g.x - mx) * (g.y - my);
      syy += (g.y - my) * (g.y - my);
    }
    // Smallest eigenvalue of the scatter matrix against its trace: 0 exactly when the centres are collinear.
    const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
    const double lmin = tr / 2 - std::sqrt(std::max(tr * tr / 4 - det, 0.0));
    return lmin > 1e-9 * tr;
  }

  ex unit_length(const Quantity& a, const Quantity& b, const YAML::Node& node, const std::string& field) const {
    const double na = number(a.value, a.pos, a.field), nb = number(b.value, b.pos, b.field);
    if (std::hypot(na, nb) < 1e-12) fail(node, field, "expected a non-zero vector, got length 0");
    return GiNaC::sqrt(a.value * a.value + b.value * b.value);
  }

  void validate(Spec& spec) const {
    require_sign(spec.platform.mass, true);
    require_sign(spec.platform.inertia, false);
    require_sign(spec.platform.com_height, false);
    for (const auto& w : spec.wheels) {
      if (w.mu_given) require_sign(w.mu, true);
      require_sign(w.radius, true);
      require_sign(w.mass, false);
      require_sign(w.inertia_axial, false);
      require_sign(w.inertia_diametral, false);
    }
    if (spec.wheels.size() < 3)
      throw UserError(spec.wheels_pos, "wheels",
                       "expected at least 3 wheels (a plane vehicle needs three independent rolling constraints to be "
                       "controllable), got " + std::to_string(spec.wheels.size()));
    std::vector<WheelCentre> geo;
    for (const auto& w : spec.wheels) {
      geo.push_back({w.name, number(w.x.value, w.x.pos, w.x.field), number(w.y.value, w.y.pos, w.y.field)});
      number(w.roller_x, w.pos, "roller axis");  // a real number (the controllability stage evaluates it)
      number(w.roller_y, w.pos, "roller axis");
    }
    // Two wheels at one place (on the plane: one contact point) would be one wheel with two constraints.
    double size = 0;
    for (const auto& g : geo) size = std::max(size, std::hypot(g.x, g.y));
    for (size_t j = 0; j < geo.size(); ++j)
      for (size_t i = 0; i < j; ++i)
        if (std::hypot(geo[j].x - geo[i].x, geo[j].y - geo[i].y) <= 1e-9 * std::max(size, 1e-300)) {
          const WheelSpec& w = spec.wheels[j];
          const std::string field = w.x.field.substr(0, w.x.field.rfind('['));
          throw UserError(w.x.pos, field, "wheel '" + w.name + "' is at the same position as wheel '" + geo[i].name +
                                               "' (line " + std::to_string(spec.wheels[i].x.pos.line) +
                                               "): two wheels cannot touch the ground at one point; expected distinct positions");
        }
    // Only where the spec asks for the contact analysis (a CoM height or a friction coefficient): a layout with
    // collinear wheels is otherwise a valid (uncontrollable) vehicle to derive and certify.
    bool contact = spec.platform.com_height_given;
    for (const auto& w : spec.wheels) contact = contact || w.mu_given;
    spec.loads_determined = stands(geo);
    if (contact && !spec.loads_determined)
      throw UserError(spec.wheels_pos, "wheels",
                       "the wheel centres lie on one line: the platform cannot stand on them (its normal loads are "
                       "undetermined); expected wheels that span the plane");
  }
};

}  // namespace

// -----------------------------------------------------------------------------------------------------------------

bool is_reserved_name(const std::string& name) {
  static const std::set<std::string> reserved = {
      "x", "y", "phi", "v1", "v2", "omega", "t", "pi", "Pi", "Euler", "Catalan", "I", "sqrt", "sin", "cos", "tan",
      "v1dot", "v2dot", "omegadot", "exp", "log", "pow", "atan", "asin", "acos", "abs", "deg", "p", "c", "u", "xdot", "T", "tanh",
      // sphere states and accelerations
      "omega1", "omega2", "omega3", "gamma1", "gamma2", "gamma3", "omega1dot", "omega2dot", "omega3dot", "q0", "q1", "q2", "q3",
      // C++ keywords a parameter could plausibly be called
      "auto", "const", "double", "float", "int", "long", "short", "char", "default", "delete", "new", "this",
      "return", "static", "struct", "class", "template", "typename", "namespace", "using", "if", "else", "for",
      "while", "do", "switch", "case", "break", "continue", "true", "false", "void", "inline", "constexpr"};
  if (reserved.count(name)) return true;
  // c_, d_, part_, Ps_: names of the generated code's constants and locals
  for (const char* prefix : {"tau_", "rate_", "lambda_", "angle_", "omnigen_", "c_", "d_", "part_", "Ps_", "current_", "voltage_", "pwm_"})
    if (name.rfind(prefix, 0) == 0) return true;
  return false;
}

GiNaC::ex parse_spec_expression(const std::string& text, const std::vector<std::string>& known, const SourcePos& pos,
                                const std::string& field) {
  // GiNaC's lexer skips every isspace() character; the checks below look for ' ' only, so the others become ' '
  // first (else "zeta\t(1e6)" passed the function check and hung). Messages quote this form: one line each.
  std::string spaced = text;
  for (char& ch : spaced)
    if (std::isspace(static_cast<unsigned char>(ch))) ch = ' ';
  if (spaced.find_first_not_of(' ') == std::string::npos)
    throw UserError(pos, field, "expected a number or an expression of parameters, got an empty value");
  if (const std::string limit = expression_limits(spaced); !limit.empty())
    throw UserError(pos, field, limit + " in expression '" + spaced.substr(0, 80) + (spaced.size() > 80 ? "...'" : "'"));
  // A bare parameter name (most fields of a spec with named parameters) is that parameter's symbol, as the parser
  // would return; building the parser and its table costs more than the rest of the field.
  if (std::find(known.begin(), known.end(), spaced) != known.end()) return sym(spaced);
  GiNaC::symtab table;
  for (const auto& name : known) table[name] = sym(name);
  table["pi"] = GiNaC::Pi;
  table["Pi"] = GiNaC::Pi;
  GiNaC::parser reader(table, true);
  try {
    return reader(exact_literals(spaced));
  } catch (const std::exception& e) {
    // GiNaC reports an unknown name (strict mode) as '... symbol "name" not found': say which parameter.
    const std::string what = e.what();
    const auto q = what.find('"');
    if (what.find("not found") != std::string::npos && q != std::string::npos) {
      const std::string name = what.substr(q + 1, what.find('"', q + 1) - q - 1);
      std::string msg = "undefined parameter '" + name + "' in expression '" + spaced + "'";
      msg += known.empty() ? " (parameter values must be numbers)" : " (defined parameters: " + join(known, ", ") + ")";
      throw UserError(pos, field, msg);
    }
    throw UserError(pos, field, "expected a number or an expression of parameters, could not parse '" + spaced + "'");
  }
}

double evaluate(const GiNaC::ex& e, const GiNaC::exmap& values) {
  const ex v = GiNaC::evalf(e.subs(values));
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
    throw std::runtime_error("expression does not evaluate to a real number");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

GiNaC::exmap Spec::parameter_values() const {
  GiNaC::exmap m;
  for (const auto& p : parameters) m[sym(p.name)] = p.value;
  return m;
}

GiNaC::lst Spec::parameter_symbols() const {
  GiNaC::lst l;
  for (const auto& p : parameters) l.append(sym(p.name));
  return l;
}

Spec parse_spec_string(const std::string& text, const std::string& filename) {
  return Reader(filename).read(text);
}

Spec parse_spec_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError({path, 0, 0}, "", "cannot open the spec file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_spec_string(ss.str(), path);
}

}  // namespace omnigen
