// What turns a wheel's logged input into its axle torque: the actuator (torque, current, voltage or PWM into a DC
// motor) and the axle friction of the spec, as one affine-in-the-input law
//     tau_axle = gain * u - damping * rate - coulomb * tanh(rate / eps).
#pragma once

#include <ginac/ginac.h>

#include <string>

#include "spec/spec.hpp"

namespace omnigen {

struct AxleTorqueLaw {
  std::string input_name;   // tau_<wheel>, current_<wheel>, voltage_<wheel> or pwm_<wheel>
  std::string unit, description;
  GiNaC::ex gain;           // d tau / d u: 1, N k, N k / R, N k V_s / R
  GiNaC::ex damping;        // viscous + back-EMF (N^2 k^2 / R for voltage and pwm)
  GiNaC::ex coulomb, eps;
  bool plain = true;        // torque input without friction: tau_axle = u
};

// One per-wheel drive model for the plane and the sphere: the same keys give the same law and input kind.
AxleTorqueLaw axle_torque_law(const std::string& wheel, const FrictionSpec& friction, const ActuatorSpec& actuator);
AxleTorqueLaw axle_torque_law(const WheelSpec& wheel);
AxleTorqueLaw axle_torque_law(const SphereWheelSpec& wheel);

// The axle torque for input u and spin rate `rate`, with the law's coefficients (or stand-ins for them).
GiNaC::ex axle_torque(const GiNaC::ex& gain, const GiNaC::ex& damping, const GiNaC::ex& coulomb, const GiNaC::ex& eps,
                      const GiNaC::ex& u, const GiNaC::ex& rate);

}  // namespace omnigen
