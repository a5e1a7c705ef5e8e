#include "spec/fields.hpp"

#include <cmath>
#include <algorithm>
#include <optional>
#include <cctype>
#include <set>
#include <sstream>

#include "safe_text.hpp"

namespace omnigen::spec_detail {

using GiNaC::ex;

SourcePos pos_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::string fmt_double(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

void FieldReader::fail(const YAML::Node& node, const std::string& field, const std::string& message) const {
  throw UserError(pos_of(node, file_), field, message);
}

YAML::Node FieldReader::required(const YAML::Node& map, const std::string& key, const std::string& where) const {
  YAML::Node n = map[key];
  if (!n) {
    const std::string field = where.empty() ? key : where + "." + key;
    fail(map, field, "missing required field '" + key + "'" + (where.empty() ? "" : " in " + where));
  }
  return n;
}

void FieldReader::check_keys(const YAML::Node& map, const std::string& where, const std::vector<std::string>& allowed) const {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string field = where.empty() ? key : where + "." + key;
    if (!seen.insert(key).second) fail(it->first, field, "duplicate key '" + key + "'");
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string best;
    int best_d = 1 << 30;
    for (const auto& a : allowed) {
      const int d = edit_distance(key, a);
      if (d < best_d) best_d = d, best = a;
    }
    std::string msg = "unknown key '" + key + "'";
    if (best_d <= std::max<int>(2, static_cast<int>(key.size()) / 3)) msg += "; did you mean '" + best + "'?";
    msg += " (valid keys: " + join(allowed, ", ") + ")";
    fail(it->first, field, msg);
  }
}

std::string FieldReader::string_field(const YAML::Node& n, const std::string& field) const {
  if (!n.IsScalar()) fail(n, field, "expected a string");
  // Texts of a spec end up in generated headers (descriptions and units in comments, names as code): one line of
  // printable UTF-8, else the user's error (docs/security.md).
  if (const auto bad = safe_text::find_forbidden(n.Scalar())) {
    size_t index = 1;  // 1-based, in characters: the text before it is valid UTF-8
    for (size_t k = 0; k < bad->offset; ++k) index += (static_cast<unsigned char>(n.Scalar()[k]) & 0xC0) != 0x80 ? 1 : 0;
    fail(n, field, "character " + std::to_string(index) + " of the text is " + bad->what +
                       "; expected one line of printable text (no control, bidirectional-control or non-UTF-8 characters)");
  }
  return n.Scalar();
}

ex FieldReader::expression(const YAML::Node& n, const std::string& field) const {
  if (!n.IsScalar())
    fail(n, field, std::string("expected a number or an expression of parameters, got a ") +
                       (n.IsSequence() ? "list" : n.IsMap() ? "mapping" : "null"));
  const ex value = parse_spec_expression(n.Scalar(), known_, pos_of(n, file_), field);
  check_dimension(value, n, field);
  return value;
}

namespace {
// The dimension a spec field expects, from its last key (indices dropped); nullopt for fields without one.
std::optional<units::Dimension> field_dimension(const std::string& field) {
  using namespace units::dims;
  // The body friction's keys (a force and a speed where the axle friction has a torque and a rate), under
  // platform (plane, sphere) or vehicle (sphere totals).
  static const std::map<std::string, units::Dimension> body = {
      {"coulomb", force}, {"viscous", units::Dimension{{0, 1, -1, 0, 0}}}, {"yaw_coulomb", torque},
      {"yaw_viscous", viscous}, {"eps", speed}, {"eps_yaw", angular_rate}};
  for (const std::string prefix : {"platform.friction.", "vehicle.friction."})
    if (field.compare(0, prefix.size(), prefix) == 0)
      if (const auto b = body.find(field.substr(prefix.size())); b != body.end()) return b->second;
  std::string key = field.substr(field.rfind('.') == std::string::npos ? 0 : field.rfind('.') + 1);
  key = key.substr(0, key.find('['));
  static const std::map<std::string, units::Dimension> table = {
      {"mass", mass}, {"inertia", inertia}, {"inertia_axial", inertia}, {"inertia_diametral", inertia},
      {"position", length}, {"com", length}, {"radius", length}, {"drive_angle", none}, {"roller_angle", none},
      {"viscous", viscous}, {"coulomb", torque}, {"eps", angular_rate}, {"torque_constant", motor_constant},
      {"resistance", resistance}, {"supply_voltage", voltage}, {"gear_ratio", none}, {"gravity", acceleration}};
  const auto it = table.find(key);
  if (it == table.end()) return std::nullopt;
  return it->second;
}
}  // namespace

void FieldReader::check_dimension(const ex& value, const YAML::Node& n, const std::string& field) const {
  // A bare angle is radians; an angle beyond one turn was most likely meant in degrees.
  const std::string key = field.substr(field.rfind('.') == std::string::npos ? 0 : field.rfind('.') + 1);
  // (Only a number written as such: a parameter or an expression may be any angle the user computed.)
  if ((key == "drive_angle" || key == "roller_angle") && GiNaC::is_a<GiNaC::numeric>(value)) {
    const double v = number(value, pos_of(n, file_), field);
    if (std::abs(v) > 2 * M_PI) {
      const SourcePos at = pos_of(n, file_);
      std::ostringstream w;
      w << at.file << ":" << at.line << ":" << at.column << ": field '" << field << "': the angle " << fmt_double(v)
        << " is in radians (bare angles are radians) and exceeds 2 pi; did you mean " << n.Scalar() << "deg?";
      warnings_.push_back(w.str());
    }
  }
  if (!GiNaC::is_a<GiNaC::symbol>(value)) return;
  const auto pu = parameter_units_.find(GiNaC::ex_to<GiNaC::symbol>(value).get_name());
  const auto expected = field_dimension(field);
  if (pu == parameter_units_.end() || !expected || pu->second.dimension.same_si(*expected)) return;
  std::ostringstream m;
  m << "parameter '" << pu->first << "' is " << units::describe(pu->second.dimension) << " (unit '" << pu->second.unit
    << "'), expected " << units::describe(*expected) << " (" << units::si_name(*expected) << ")";
  fail(n, field, m.str());
}

Quantity FieldReader::quantity(const YAML::Node& n, const std::string& field) const {
  return {expression(n, field), pos_of(n, file_), field};
}

Quantity FieldReader::optional_quantity(const YAML::Node& map, const std::string& key, const std::string& where, int fallback) const {
  if (map[key]) return quantity(map[key], where + "." + key);
  return {ex(fallback), pos_of(map, file_), where + "." + key};
}

std::pair<Quantity, Quantity> FieldReader::vector2(const YAML::Node& n, const std::string& field) const {
  if (!n.IsSequence() || n.size() != 2) fail(n, field, "expected a list of two numbers [x, y]");
  return {quantity(n[0], field + "[0]"), quantity(n[1], field + "[1]")};
}

double FieldReader::number(const ex& e, const SourcePos& pos, const std::string& field) const {
  double v = 0;
  try {
    v = evaluate(e, values_);
  } catch (const std::exception&) {
    std::ostringstream s;
    s << GiNaC::evalf(e.subs(values_));
    throw UserError(pos, field, "expected a real number, the expression evaluates to " + s.str());
  }
  if (!(std::abs(v) <= 1e300)) throw UserError(pos, field, "expected a number of magnitude at most 1e300");
  return v;
}

void FieldReader::require_sign(const Quantity& q, bool strictly_positive) const {
  const double v = number(q.value, q.pos, q.field);
  if (strictly_positive ? !(v > 0) : !(v >= 0))
    throw UserError(q.pos, q.field, std::string("expected a ") + (strictly_positive ? "positive" : "non-negative") +
                                         " value, got " + fmt_double(v));
}

FrictionSpec FieldReader::read_friction(const YAML::Node& w, const std::string& where) const {
  FrictionSpec fr;
  const YAML::Node f = w["friction"];
  const std::string field = where + ".friction";
  fr.viscous = {ex(0), pos_of(w, file_), field + ".viscous"};
  fr.coulomb = {ex(0), pos_of(w, file_), field + ".coulomb"};
  fr.eps = {GiNaC::numeric(1, 100), pos_of(w, file_), field + ".eps"};
  if (!f) return fr;
  if (!f.IsMap()) fail(f, field, "expected a mapping with keys viscous, coulomb, eps");
  check_keys(f, field, {"viscous", "coulomb", "eps"});
  fr.present = true;
  if (f["viscous"]) fr.viscous = quantity(f["viscous"], field + ".viscous");
  if (f["coulomb"]) fr.coulomb = quantity(f["coulomb"], field + ".coulomb");
  if (f["eps"]) fr.eps = quantity(f["eps"], field + ".eps");
  require_sign(fr.viscous, false);
  require_sign(fr.coulomb, false);
  require_sign(fr.eps, true);
  return fr;
}

BodyFrictionSpec FieldReader::read_body_friction(const YAML::Node& body, const std::string& where) const {
  BodyFrictionSpec f;
  const std::string field = where + ".friction";
  const SourcePos at = pos_of(body, file_);
  f.coulomb = {ex(0), at, field + ".coulomb"};
  f.viscous = {ex(0), at, field + ".viscous"};
  f.yaw_coulomb = {ex(0), at, field + ".yaw_coulomb"};
  f.yaw_viscous = {ex(0), at, field + ".yaw_viscous"};
  f.eps = {GiNaC::numeric(1, 100), at, field + ".eps"};
  f.eps_yaw = {GiNaC::numeric(1, 100), at, field + ".eps_yaw"};
  const YAML::Node n = body["friction"];
  if (!n) return f;
  if (!n.IsMap()) fail(n, field, "expected a mapping with keys coulomb, viscous, yaw_coulomb, yaw_viscous, eps, eps_yaw");
  check_keys(n, field, {"coulomb", "viscous", "yaw_coulomb", "yaw_viscous", "eps", "eps_yaw"});
  f.present = true;
  f.pos = pos_of(n, file_);
  for (Quantity* q : {&f.coulomb, &f.viscous, &f.yaw_coulomb, &f.yaw_viscous, &f.eps, &f.eps_yaw}) {
    const std::string key = q->field.substr(field.size() + 1);
    if (n[key]) *q = quantity(n[key], q->field);
  }
  for (const Quantity* q : {&f.coulomb, &f.viscous, &f.yaw_coulomb, &f.yaw_viscous}) require_sign(*q, false);
  require_sign(f.eps, true);
  require_sign(f.eps_yaw, true);
  return f;
}

ActuatorSpec FieldReader::read_actuator(const YAML::Node& w, const std::string& where) const {
  const YAML::Node a = w["actuator"];
  const std::string field = where + ".actuator";
  ActuatorSpec act;
  act.pos = pos_of(a ? a : w, file_);
  act.torque_constant = {ex(0), act.pos, field + ".torque_constant"};
  act.gear_ratio = {ex(1), act.pos, field + ".gear_ratio"};
  act.resistance = {ex(0), act.pos, field + ".resistance"};
  act.supply_voltage = {ex(0), act.pos, field + ".supply_voltage"};
  if (!a) return act;
  if (!a.IsMap()) fail(a, field, "expected a mapping with keys type, torque_constant, gear_ratio, resistance, supply_voltage");
  check_keys(a, field, {"type", "torque_constant", "gear_ratio", "resistance", "supply_voltage"});
  if (a["type"]) act.type = string_field(a["type"], field + ".type");
  // The keys each type uses; any other key is an error (it would silently be ignored).
  std::vector<std::string> uses;
  if (act.type == "torque") uses = {};
  else if (act.type == "current") uses = {"torque_constant", "gear_ratio"};
  else if (act.type == "voltage") uses = {"torque_constant", "gear_ratio", "resistance"};
  else if (act.type == "pwm") uses = {"torque_constant", "gear_ratio", "resistance", "supply_voltage"};
  else fail(a["type"], field + ".type", "expected one of torque, current, voltage, pwm, got '" + act.type + "'");
  for (const char* key : {"torque_constant", "gear_ratio", "resistance", "supply_voltage"}) {
    const bool used = std::find(uses.begin(), uses.end(), key) != uses.end();
    if (a[key] && !used) fail(a[key], field + "." + key, "'" + std::string(key) + "' is not used by a '" + act.type + "' actuator (it uses: " + (uses.empty() ? std::string("nothing") : join(uses, ", ")) + ")");
    if (!a[key] && used && std::string(key) != "gear_ratio")
      fail(a, field + "." + key, "missing required field '" + std::string(key) + "' for a '" + act.type + "' actuator");
  }
  if (a["torque_constant"]) act.torque_constant = quantity(a["torque_constant"], field + ".torque_constant");
  if (a["gear_ratio"]) act.gear_ratio = quantity(a["gear_ratio"], field + ".gear_ratio");
  if (a["resistance"]) act.resistance = quantity(a["resistance"], field + ".resistance");
  if (a["supply_voltage"]) act.supply_voltage = quantity(a["supply_voltage"], field + ".supply_voltage");
  for (const Quantity* q : {&act.torque_constant, &act.gear_ratio, &act.resistance, &act.supply_voltage})
    if (a[q->field.substr(field.size() + 1)]) require_sign(*q, true);
  return act;
}

}  // namespace omnigen::spec_detail
