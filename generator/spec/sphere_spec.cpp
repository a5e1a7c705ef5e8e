#include "spec/sphere_spec.hpp"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <set>

namespace omnigen {

using GiNaC::ex;
using spec_detail::FieldReader;
using spec_detail::fmt_double;

namespace {

using Ex3 = std::array<ex, 3>;

ex dot(const Ex3& a, const Ex3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Ex3 cross(const Ex3& a, const Ex3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Ex3 values(const Vector3& v) { return {v[0].value, v[1].value, v[2].value}; }

class SphereReader {
 public:
  explicit SphereReader(const FieldReader& r) : r_(r) {}

  void read(const YAML::Node& root, Spec& spec, const std::function<void()>& read_parameters) {
    r_.check_keys(root, "", {"name", "surface", "parameters", "platform", "vehicle", "wheels", "description"});
    spec.name = r_.string_field(r_.required(root, "name", ""), "name");
    if (!spec_detail::is_identifier(spec.name))
      r_.fail(root["name"], "name", "expected an identifier (letters, digits, _), got '" + spec.name + "'");
    read_parameters();
    read_surface(root["surface"], spec.sphere());
    read_body(root, spec.sphere());
    read_wheels(r_.required(root, "wheels", ""), spec.sphere());
    validate(spec);
  }

 private:
  const FieldReader& r_;

  double num(const Quantity& q) const { return r_.number(q.value, q.pos, q.field); }
  double num(const ex& e, const SourcePos& pos, const std::string& field) const { return r_.number(e, pos, field); }

  void read_surface(const YAML::Node& s, SphereSpec& sp) const {
    r_.check_keys(s, "surface", {"sphere"});
    const YAML::Node n = s["sphere"];
    if (!n.IsMap()) r_.fail(n, "surface.sphere", "expected a mapping with keys radius, side, gravity");
    r_.check_keys(n, "surface.sphere", {"radius", "side", "gravity", "orientation"});
    if (n["orientation"]) {
      const std::string o = r_.string_field(n["orientation"], "surface.sphere.orientation");
      if (o != "quaternion" && o != "none")
        r_.fail(n["orientation"], "surface.sphere.orientation", "expected 'quaternion' (adds q0..q3 to the state) or 'none', got '" + o + "'");
      sp.quaternion = o == "quaternion";
    }
    sp.radius = r_.quantity(r_.required(n, "radius", "surface.sphere"), "surface.sphere.radius");
    r_.require_sign(sp.radius, true);
    const std::string side = r_.string_field(r_.required(n, "side", "surface.sphere"), "surface.sphere.side");
    if (side != "inside" && side != "outside")
      r_.fail(n["side"], "surface.sphere.side", "expected 'inside' (wheels on the inner face of a fixed spherical shell) or 'outside', got '" + side + "'");
    sp.inside = side == "inside";
    sp.gravity = n["gravity"] ? r_.quantity(n["gravity"], "surface.sphere.gravity")
                              : Quantity{ex(GiNaC::numeric(981, 100)), r_.pos(n), "surface.sphere.gravity"};
  }

  Vector3 vector3(const YAML::Node& n, const std::string& field) const {
    if (!n.IsSequence() || n.size() != 3) r_.fail(n, field, "expected a list of three numbers [x, y, z]");
    return {r_.quantity(n[0], field + "[0]"), r_.quantity(n[1], field + "[1]"), r_.quantity(n[2], field + "[2]")};
  }

  // [I1, I2, I3] (principal axes = body axes) or a symmetric 3x3 [[..], [..], [..]].
  Tensor3 tensor(const YAML::Node& n, const std::string& field) const {
    Tensor3 t;
    const SourcePos p = r_.pos(n);
    const char* expected = "expected [I1, I2, I3] (diagonal) or a symmetric 3x3 list [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]";
    if (!n.IsSequence() || n.size() != 3) r_.fail(n, field, expected);
    const bool diagonal = n[0].IsScalar();
    for (int i = 0; i < 3; ++i) {
      if (diagonal != n[i].IsScalar() || (!diagonal && (!n[i].IsSequence() || n[i].size() != 3))) r_.fail(n[i], field, expected);
      for (int j = 0; j < 3; ++j) {
        std::string f = field;
        f.append("[").append(std::to_string(i)).append("]");
        if (!diagonal) f.append("[").append(std::to_string(j)).append("]");
        if (diagonal) t[i][j] = i == j ? r_.quantity(n[i], f) : Quantity{ex(0), p, f};
        else t[i][j] = r_.quantity(n[i][j], f);
      }
    }
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const double a = num(t[i][j]), b = num(t[j][i]);
        if (std::abs(a - b) > 1e-12 * std::max({1.0, std::abs(a), std::abs(b)}))
          throw UserError(t[j][i].pos, t[j][i].field, "the inertia tensor must be symmetric: [" + std::to_string(i) + "][" +
                                                           std::to_string(j) + "] = " + fmt_double(a) + " but [" + std::to_string(j) +
                                                           "][" + std::to_string(i) + "] = " + fmt_double(b));
      }
    return t;
  }

  void read_body(const YAML::Node& root, SphereSpec& sp) const {
    if (root["platform"] && root["vehicle"])
      r_.fail(root["vehicle"], "vehicle", "give either platform (about its own centre of mass) or vehicle (totals about the sphere's centre), not both");
    if (!root["platform"] && !root["vehicle"])
      r_.fail(root, "platform", "missing required field 'platform' (mass, inertia about its own centre of mass, com) or 'vehicle' (totals: mass, inertia about the sphere's centre, com)");
    sp.totals = static_cast<bool>(root["vehicle"]);
    const std::string where = sp.totals ? "vehicle" : "platform";
    const YAML::Node n = root[where];
    if (!n.IsMap()) r_.fail(n, where, "expected a mapping with keys mass, inertia, com, friction");
    r_.check_keys(n, where, {"mass", "inertia", "com", "friction"});
    sp.mass = r_.quantity(r_.required(n, "mass", where), where + ".mass");
    sp.inertia = tensor(r_.required(n, "inertia", where), where + ".inertia");
    if (n["com"]) sp.com = vector3(n["com"], where + ".com");
    else
      for (int i = 0; i < 3; ++i) sp.com[i] = {ex(0), r_.pos(n), where + ".com[" + std::to_string(i) + "]"};
    sp.friction = r_.read_body_friction(n, where);
  }

  // A unit vector from a spec vector (checked non-zero).
  Ex3 unit(const Vector3& v, const YAML::Node& node, const std::string& field) const {
    const double a = num(v[0]), b = num(v[1]), c = num(v[2]);
    if (std::sqrt(a * a + b * b + c * c) < 1e-12) r_.fail(node, field, "expected a non-zero vector, got length 0");
    const ex len = GiNaC::sqrt(dot(values(v), values(v)));
    return {v[0].value / len, v[1].value / len, v[2].value / len};
  }

  void read_wheels(const YAML::Node& n, SphereSpec& sp) const {
    if (!n.IsSequence()) r_.fail(n, "wheels", "expected a list of wheels");
    sp.wheels_pos = r_.pos(n);
    std::set<std::string> names;
    std::vector<std::pair<std::string, std::array<double, 3>>> contacts;
    const double R = num(sp.radius);
    const int sigma = sp.inside ? 1 : -1;
    for (size_t i = 0; i < n.size(); ++i) {
      const YAML::Node w = n[i];
      const std::string where = "wheels[" + std::to_string(i) + "]";
      if (!w.IsMap()) r_.fail(w, where, "expected a mapping with keys name, position, axle, roller_axis or roller_angle, radius, ...");
      r_.check_keys(w, where, {"name", "position", "axle", "roller_axis", "roller_angle", "radius", "mass", "inertia_axial",
                               "inertia_diametral", "s", "friction", "actuator", "mu"});
      SphereWheelSpec ws;
      ws.pos = r_.pos(w);
      ws.name = r_.string_field(r_.required(w, "name", where), where + ".name");
      if (!spec_detail::is_identifier(ws.name)) r_.fail(w["name"], where + ".name", "expected an identifier (letters, digits, _)");
      if (!names.insert(ws.name).second) r_.fail(w["name"], where + ".name", "duplicate wheel name '" + ws.name + "'");
      ws.radius = r_.quantity(r_.required(w, "radius", where), where + ".radius");
      r_.require_sign(ws.radius, true);
      const double h = num(ws.radius);
      if (sp.inside && !(h < R))
        throw UserError(ws.radius.pos, ws.radius.field, "a wheel inside the sphere needs radius h < R = " + fmt_double(R) + ", got " + fmt_double(h));
      ws.position = vector3(r_.required(w, "position", where), where + ".position");
      ws.mass = r_.optional_quantity(w, "mass", where, 0);
      ws.inertia_axial = r_.quantity(r_.required(w, "inertia_axial", where), where + ".inertia_axial");
      ws.inertia_diametral = r_.optional_quantity(w, "inertia_diametral", where, 0);
      ws.mu_given = static_cast<bool>(w["mu"]);
      ws.mu = r_.optional_quantity(w, "mu", where, 0);
      if (ws.mu_given) r_.require_sign(ws.mu, true);
      ws.friction = r_.read_friction(w, where);
      ws.actuator = r_.read_actuator(w, where);

      // The centre lies on the sphere of radius R - h (inside) or R + h (outside), so the wheel touches the
      // surface on the radial line through its centre.
      const Ex3 r = values(ws.position);
      const double rx = num(ws.position[0]), ry = num(ws.position[1]), rz = num(ws.position[2]);
      const double dist = std::sqrt(rx * rx + ry * ry + rz * rz), want = R - sigma * h;
      if (std::abs(dist - want) > 1e-9 * std::max(1.0, R))
        r_.fail(w["position"], where + ".position",
                "the wheel centre must be at distance R " + std::string(sp.inside ? "- h" : "+ h") + " = " + fmt_double(want) +
                    " from the sphere's centre (side: " + (sp.inside ? "inside" : "outside") + "), got |position| = " + fmt_double(dist));
      // Each wheel touches the sphere at R r / |r|: two wheels on one radial line would share the contact point.
      for (const auto& [other, dir] : contacts) {
        const double d = std::hypot(std::hypot(rx / dist - dir[0], ry / dist - dir[1]), rz / dist - dir[2]);
        if (d <= 1e-9)
          r_.fail(w["position"], where + ".position", "wheel '" + ws.name + "' touches the sphere at the same point as wheel '" +
                                                         other + "' (the same direction from the centre); expected distinct contact points");
      }
      contacts.push_back({ws.name, {rx / dist, ry / dist, rz / dist}});

      const YAML::Node an = r_.required(w, "axle", where);
      const Vector3 axle = vector3(an, where + ".axle");
      ws.axle = unit(axle, an, where + ".axle");
      const double nr = num(dot(ws.axle, r), ws.pos, where + ".axle");
      if (std::abs(nr) > 1e-9 * dist)
        r_.fail(an, where + ".axle", "the axle must be tangent to the sphere at the wheel (perpendicular to position), got "
                                     "axle . position / |position| = " + fmt_double(nr / dist));
      // Local up u (from the contact into the vehicle): -r/|r| inside, +r/|r| outside; drive tau = n x u.
      const ex Rw = sp.radius.value - sigma * ws.radius.value;
      const Ex3 up = {-sigma * r[0] / Rw, -sigma * r[1] / Rw, -sigma * r[2] / Rw};
      ws.drive = cross(ws.axle, up);

      if (w["roller_axis"] && w["roller_angle"]) r_.fail(w["roller_angle"], where + ".roller_angle", "give either roller_angle or roller_axis, not both");
      YAML::Node roller_node = w;
      std::string roller_field = where + ".roller_angle";
      if (w["roller_axis"]) {
        roller_node.reset(w["roller_axis"]);  // reset: operator= would assign the node's content
        roller_field = where + ".roller_axis";
        ws.roller = unit(vector3(roller_node, roller_field), roller_node, roller_field);
        const double ar = num(dot(ws.roller, r), ws.pos, roller_field);
        if (std::abs(ar) > 1e-9 * dist)
          r_.fail(roller_node, roller_field, "the roller axis must be tangent to the sphere at the contact (perpendicular to position), got "
                                             "roller_axis . position / |position| = " + fmt_double(ar / dist));
        ws.cos_gamma = dot(ws.roller, ws.drive);
      } else {
        if (w["roller_angle"]) roller_node.reset(w["roller_angle"]);
        const ex gamma = w["roller_angle"] ? r_.expression(w["roller_angle"], roller_field) : ex(0);
        ws.cos_gamma = GiNaC::cos(gamma);
        for (int k = 0; k < 3; ++k) ws.roller[k] = GiNaC::cos(gamma) * ws.drive[k] + GiNaC::sin(gamma) * ws.axle[k];
      }
      const double s = num(sphere_geometric_s(sp, ws), ws.pos, roller_field);
      if (std::abs(s) < 1e-9)
        r_.fail(roller_node, roller_field, "s_i = (n_i x r_i, alpha_i)/R = 0: the roller axis is parallel to the axle, so the "
                                           "wheel's spin does not enter its rolling constraint (expected |roller_angle| < 90deg)");
      if (w["s"]) {
        ws.s_given = true;
        ws.s = r_.quantity(w["s"], where + ".s");
        if (std::abs(num(ws.s)) < 1e-12)
          throw UserError(ws.s.pos, ws.s.field, "expected a non-zero s_i (the constraint is rate_i + (omega, rho_i)/(s_i h_i) = 0)");
      }
      sp.wheels.push_back(ws);
    }
  }

  void validate(Spec& spec) const {
    SphereSpec& sp = spec.sphere();
    r_.require_sign(sp.mass, false);
    num(sp.gravity);
    for (const auto& w : sp.wheels) {
      r_.require_sign(w.mass, false);
      r_.require_sign(w.inertia_axial, false);
      r_.require_sign(w.inertia_diametral, false);
      if (w.s_given) {
        const double geo = num(sphere_geometric_s(sp, w), w.pos, w.s.field), given = num(w.s);
        if (std::abs(geo - given) > 1e-12 * std::abs(geo))
          spec.warnings.push_back(w.s.field + " = " + fmt_double(given) + " overrides the geometric s_i = (n_i x r_i, alpha_i)/R = " +
                                  fmt_double(geo) + ": the model's wheel rates then violate the rolling constraint (not physical)");
      }
    }
    if (sp.friction.present) require_body_friction_centre(sp);
    bool contact = false;
    for (const auto& w : sp.wheels) contact = contact || w.mu_given;
    spec.loads_determined = contacts_span_3d(sp);
    if (contact && !spec.loads_determined)
      throw UserError(sp.wheels_pos, "wheels",
                       "the contact directions r_i / |r_i| lie in one plane through the sphere's centre: the normal loads "
                       "cannot balance a force across that plane (they are undetermined); expected contacts that span 3-D");
  }

  // The body friction acts at the whole vehicle's centre of mass r_c and turns about the sphere's radius through
  // it: both need r_c defined (a positive total mass) and away from the sphere's centre.
  void require_body_friction_centre(const SphereSpec& sp) const {
    double m = num(sp.mass), mc[3];
    for (int k = 0; k < 3; ++k) mc[k] = num(sp.mass) * num(sp.com[static_cast<size_t>(k)]);
    if (!sp.totals)
      for (const auto& w : sp.wheels) {
        m += num(w.mass);
        for (int k = 0; k < 3; ++k) mc[k] += num(w.mass) * num(w.position[static_cast<size_t>(k)]);
      }
    const std::string field = (sp.totals ? "vehicle" : "platform") + std::string(".friction");
    if (!(m > 0))
      throw UserError(sp.friction.pos, field, "body friction acts at the vehicle's centre of mass, but its total mass is " +
                                                   fmt_double(m) + "; expected a positive mass");
    const double dist = std::sqrt(mc[0] * mc[0] + mc[1] * mc[1] + mc[2] * mc[2]) / m;
    if (!(dist > 1e-9 * num(sp.radius)))
      throw UserError(sp.friction.pos, field, "body friction acts at the vehicle's centre of mass and turns about the sphere's "
                                               "radius through it, but the centre of mass is at the sphere's centre (|r_c| = " +
                                                   fmt_double(dist) + "); expected a centre of mass away from the centre");
  }

  // The normal forces act along the contact directions r_i / |r_i| and must balance any force, so those must span
  // R^3 (not all in one plane through the centre, e.g. every contact on one great circle, or fewer than three
  // wheels). Else the header has no normal_loads, and a spec that asks for the contact analysis (a wheel's mu,
  // as on the plane) is refused.
  bool contacts_span_3d(const SphereSpec& sp) const {
    Eigen::MatrixXd D(3, static_cast<Eigen::Index>(sp.wheels.size()));
    for (size_t i = 0; i < sp.wheels.size(); ++i) {
      const auto& w = sp.wheels[i];
      double len = 0;
      for (int k = 0; k < 3; ++k) len += std::pow(num(w.position[static_cast<size_t>(k)]), 2);
      for (int k = 0; k < 3; ++k) D(k, static_cast<Eigen::Index>(i)) = num(w.position[static_cast<size_t>(k)]) / std::sqrt(len);
    }
    const Eigen::VectorXd sv = D.jacobiSvd().singularValues();
    return sv.size() >= 3 && sv(2) > 1e-9 * sv(0);
  }
};

}  // namespace

ex sphere_geometric_s(const SphereSpec& sphere, const SphereWheelSpec& w) {
  const int sigma = sphere.inside ? 1 : -1;
  return sigma * dot(cross(w.axle, values(w.position)), w.roller) / sphere.radius.value;
}

void read_sphere_spec(const FieldReader& reader, const YAML::Node& root, Spec& spec,
                      const std::function<void()>& read_parameters) {
  SphereReader(reader).read(root, spec, read_parameters);
}

}  // namespace omnigen
