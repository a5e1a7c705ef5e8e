// Reading spec fields from YAML: positions, required and unknown keys, expressions of parameters, numeric values.
// Shared by the plane reader (spec.cpp) and the sphere reader (sphere_spec.cpp), so both report errors alike.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "spec/spec.hpp"

namespace omnigen::spec_detail {

SourcePos pos_of(const YAML::Node& node, const std::string& file);
int edit_distance(const std::string& a, const std::string& b);
std::string join(const std::vector<std::string>& v, const std::string& sep);
bool is_identifier(const std::string& s);
std::string fmt_double(double v);

class FieldReader {
 public:
  explicit FieldReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  SourcePos pos(const YAML::Node& n) const { return pos_of(n, file_); }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field, const std::string& message) const;
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& where) const;
  // Unknown keys are an error with the nearest valid key suggested; duplicate keys too.
  void check_keys(const YAML::Node& map, const std::string& where, const std::vector<std::string>& allowed) const;
  std::string string_field(const YAML::Node& n, const std::string& field) const;
  GiNaC::ex expression(const YAML::Node& n, const std::string& field) const;
  Quantity quantity(const YAML::Node& n, const std::string& field) const;
  Quantity optional_quantity(const YAML::Node& map, const std::string& key, const std::string& where, int fallback) const;
  std::pair<Quantity, Quantity> vector2(const YAML::Node& n, const std::string& field) const;
  // Numeric value with every parameter at its spec value; a complex or undefined result is the user's error.
  double number(const GiNaC::ex& e, const SourcePos& pos, const std::string& field) const;
  void require_sign(const Quantity& q, bool strictly_positive) const;
  // A wheel's drive keys, the same on the plane and the sphere (where = "wheels[i]"):
  //   friction: {viscous: b, coulomb: c, eps: 0.01}: axle torque -b rate - c tanh(rate / eps); keys optional;
  //   actuator: {type: torque|current|voltage|pwm, torque_constant, gear_ratio, resistance, supply_voltage}.
  FrictionSpec read_friction(const YAML::Node& wheel, const std::string& where) const;
  ActuatorSpec read_actuator(const YAML::Node& wheel, const std::string& where) const;
  // The body friction, the same on the plane and the sphere (where = "platform" or, on a sphere, "vehicle"):
  //   friction: {coulomb: F, viscous: c, yaw_coulomb: Mz, yaw_viscous: cz, eps: v0, eps_yaw: w0}, every key optional.
  BodyFrictionSpec read_body_friction(const YAML::Node& body, const std::string& where) const;

 protected:
  // A field written as one parameter with a unit must have the field's dimension (a mass given in mm is an
  // error); parameters inside larger expressions are in SI and not checked.
  void check_dimension(const GiNaC::ex& value, const YAML::Node& n, const std::string& field) const;
  struct ParameterUnit {
    units::Dimension dimension;
    std::string unit;
  };
  std::map<std::string, ParameterUnit> parameter_units_;
  // Warnings found while reading ("file:line:column: field '...': ..."), handed to Spec::warnings.
  mutable std::vector<std::string> warnings_;
  std::string file_;
  std::vector<std::string> known_;  // parameter names usable in expressions
  GiNaC::exmap values_;
};

}  // namespace omnigen::spec_detail
