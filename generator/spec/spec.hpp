// The wheel-layout spec: what a user writes in YAML, parsed and validated, every number an exact GiNaC expression
// of the spec's named parameters. Key names are a contract (docs/conventions.md section 5).
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <string>
#include <variant>
#include <vector>

#include "omnigen/user_error.hpp"
#include "omnigen/units.hpp"

namespace omnigen {

// A number from the spec: an expression of named parameters, and where it was written.
struct Quantity {
  GiNaC::ex value;
  SourcePos pos;
  std::string field;  // e.g. "wheels[2].radius"
};

struct Parameter {
  std::string name;
  GiNaC::ex value;  // exact number in SI (e.g. 31/10, sqrt(2)/2): a value given in another unit is converted
  std::string unit;  // the unit of `value`: as written when it is SI already ("kg m^2"), else the SI spelling ("m")
  std::string given;  // "47.5 mm" when the spec's value was converted, else empty
  std::string description;
  SourcePos pos;
  bool has_dimension = false;  // a unit was given: `dimension` is its dimension (checked where used as a field)
  units::Dimension dimension;
};

// Friction of the body on the floor (optional), as generalised forces on the platform: with v_c the velocity of the
// whole vehicle's centre of mass, the force -coulomb v_c / sqrt(|v_c|^2 + eps^2) - viscous v_c acts at that centre
// of mass, and the yaw moment is -yaw_coulomb omega / sqrt(omega^2 + eps_yaw^2) - yaw_viscous omega.
struct BodyFrictionSpec {
  bool present = false;
  SourcePos pos;
  Quantity coulomb, viscous, yaw_coulomb, yaw_viscous;  // N, N s/m, N m, N m s; 0 when not given
  Quantity eps, eps_yaw;                                // m/s, rad/s; default 1/100 each
};

struct PlatformSpec {
  Quantity mass;     // > 0
  Quantity inertia;  // yaw inertia about the platform's own centre of mass, >= 0
  Quantity com_x, com_y;
  bool com_height_given = false;  // platform.com_height: height of the platform's CoM above the ground (docs/contact.md)
  Quantity com_height;            // >= 0; 0 when not given
  BodyFrictionSpec friction;      // platform.friction
};

// Friction on a wheel's axle (optional): torque -viscous * rate - coulomb * tanh(rate / eps).
struct FrictionSpec {
  bool present = false;
  Quantity viscous, coulomb, eps;  // eps default 1/100 rad/s
};

// What drives a wheel (optional; default torque): the logged input and how it becomes an axle torque.
//   torque:  input tau_<wheel> [N m], the axle torque itself
//   current: input current_<wheel> [A], tau = gear_ratio * torque_constant * current
//   voltage: input voltage_<wheel> [V], DC motor (inductance neglected): current = (V - k N rate) / R,
//            tau = N k current, with k = torque_constant = back-EMF constant, N = gear_ratio, R = resistance
//   pwm:     input pwm_<wheel> [1, duty in -1..1], V = pwm * supply_voltage, then as voltage
struct ActuatorSpec {
  std::string type = "torque";
  SourcePos pos;
  Quantity torque_constant, gear_ratio, resistance, supply_voltage;  // unused ones stay 0 (gear_ratio default 1)
};

// A wheel, normalised: whether the spec gave angles or vectors, we keep unit vectors in the body frame.
struct WheelSpec {
  std::string name;
  SourcePos pos;
  Quantity x, y;                 // centre in the body frame
  GiNaC::ex drive_x, drive_y;    // tau_i: direction the centre moves when the wheel turns positively
  GiNaC::ex roller_x, roller_y;  // a_i: roller axis = cos(gamma) tau_i + sin(gamma) n_i, n_i = e_z x tau_i
  GiNaC::ex cos_gamma;           // a_i . tau_i
  GiNaC::ex sin_gamma;           // a_i . n_i
  Quantity radius, mass, inertia_axial, inertia_diametral;
  FrictionSpec friction;
  ActuatorSpec actuator;
  bool mu_given = false;  // mu: friction coefficient at the contact (no slip check when not given)
  Quantity mu;            // > 0
};

// The vehicle on a sphere (Borisov, Kilin, Mamaev 2015, Sec. 5): body frame with origin at the sphere's centre.
// Read and validated by sphere_spec.cpp.
using Vector3 = std::array<Quantity, 3>;
using Tensor3 = std::array<std::array<Quantity, 3>, 3>;

struct SphereWheelSpec {
  std::string name;
  SourcePos pos;
  Vector3 position;                // r_i: wheel centre in the body frame, |r_i| = R - h_i inside, R + h_i outside
  std::array<GiNaC::ex, 3> axle;   // n_i, unit, tangent to the sphere at the wheel
  std::array<GiNaC::ex, 3> roller; // alpha_i, unit, tangent: cos(gamma) tau_i + sin(gamma) n_i
  std::array<GiNaC::ex, 3> drive;  // tau_i = n_i x u_i (u_i: the local up, away from the surface into the vehicle)
  GiNaC::ex cos_gamma;             // alpha_i . tau_i
  bool s_given = false;            // s: overrides Borisov's s_i (not physical unless equal to the geometric value)
  Quantity s;
  Quantity radius, mass, inertia_axial, inertia_diametral;
  bool mu_given = false;  // mu: friction coefficient at the contact, > 0 (as on the plane; no slip check without)
  Quantity mu;
  FrictionSpec friction;  // the same keys and meaning as a plane wheel's (symbolic/drive.hpp)
  ActuatorSpec actuator;
};

struct SphereSpec {
  Quantity radius;        // R
  bool inside = true;     // side: inside (wheels inside a fixed spherical shell) | outside
  Quantity gravity;       // g along the world vertical, default 9.81
  bool quaternion = false; // orientation: quaternion: the state also carries the unit quaternion q0..q3 (body to world)
  // Either the platform (mass, inertia about its own centre of mass, centre of mass) or the totals of the whole
  // vehicle (mass, inertia about the sphere's centre, centre of mass r0), wheels included.
  bool totals = false;
  Quantity mass;
  Vector3 com;
  Tensor3 inertia;
  // platform.friction or vehicle.friction: the plane's keys and law, at the whole vehicle's centre of mass, the yaw
  // moment about the sphere's radius through it (docs/sphere.md, "Body friction").
  BodyFrictionSpec friction;
  std::vector<SphereWheelSpec> wheels;
  SourcePos wheels_pos;
};

// The surface the vehicle rolls on: the plane (the Spec's platform and wheels) or a sphere (everything in the
// SphereSpec; the Spec's platform and wheels are then empty).
struct PlaneSurface {};
using Surface = std::variant<PlaneSurface, SphereSpec>;

struct Spec {
  std::string name;
  std::string file;    // as given by the user (used in messages and headers)
  std::string text;    // the file's content (hashed into generated headers)
  Surface surface;
  std::vector<Parameter> parameters;
  PlatformSpec platform;
  Quantity gravity;      // plane: surface: {plane: {gravity: g}}, default 9.81 (m/s^2), > 0
  std::vector<WheelSpec> wheels;
  SourcePos wheels_pos;  // where the wheels list starts
  std::vector<std::string> chaplygin_independent;  // chaplygin: {independent: [...]}; empty = automatic
  std::vector<std::string> warnings;
  // False once check_controllable let an uncontrollable layout through (--allow-uncontrollable): no torques
  // realise an arbitrary body acceleration, so the headers have no inverse_dynamics.
  bool controllable = true;
  // The normal loads are determined by the balance equations (plane: the wheel centres span the plane; sphere: the
  // contact directions span 3-D); else the header has no normal_loads. A spec that asks for the contact analysis
  // (mu, com_height) must have this.
  bool loads_determined = true;

  bool on_sphere() const { return std::holds_alternative<SphereSpec>(surface); }
  const SphereSpec& sphere() const { return std::get<SphereSpec>(surface); }
  SphereSpec& sphere() { return std::get<SphereSpec>(surface); }

  // Parameter name -> its exact value, for numeric evaluation of any spec expression.
  GiNaC::exmap parameter_values() const;
  // The parameter symbols in spec order.
  GiNaC::lst parameter_symbols() const;
};

// Parse and validate. Throws UserError on any problem in the file. Whether the layout is controllable is the
// next stage's question (check_controllable, analysis/controllability.hpp).
Spec parse_spec_file(const std::string& path);
Spec parse_spec_string(const std::string& text, const std::string& filename);

// Parse one expression as the spec does ("rho + l", "45deg", "sqrt(2)/2"); `known` are the allowed names.
// Decimal literals become exact rationals. Throws UserError naming `field` at `pos`.
GiNaC::ex parse_spec_expression(const std::string& text, const std::vector<std::string>& known, const SourcePos& pos,
                                const std::string& field);

// Numeric value of a spec expression with every parameter at its value.
double evaluate(const GiNaC::ex& e, const GiNaC::exmap& values);

// Names the generated code and the state vector use; a parameter may not take them.
bool is_reserved_name(const std::string& name);

}  // namespace omnigen
