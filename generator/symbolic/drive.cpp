#include "symbolic/drive.hpp"

namespace omnigen {

using GiNaC::ex;

AxleTorqueLaw axle_torque_law(const WheelSpec& w) { return axle_torque_law(w.name, w.friction, w.actuator); }
AxleTorqueLaw axle_torque_law(const SphereWheelSpec& w) { return axle_torque_law(w.name, w.friction, w.actuator); }

AxleTorqueLaw axle_torque_law(const std::string& name, const FrictionSpec& friction, const ActuatorSpec& a) {
  AxleTorqueLaw law;
  const ex k = a.torque_constant.value, N = a.gear_ratio.value, R = a.resistance.value;
  law.damping = friction.viscous.value;
  law.coulomb = friction.coulomb.value;
  law.eps = friction.eps.value;
  if (a.type == "current") {
    law.input_name = std::string("current_").append(name);  // not "lit" + s: g++ 12 -Wrestrict false positive
    law.unit = std::string("A");
    law.description = std::string("motor current of wheel ").append(name);
    law.gain = N * k;
  } else if (a.type == "voltage" || a.type == "pwm") {
    // Armature current (V - k N rate) / R (inductance neglected: electrical time constants are ms), torque N k i.
    const bool pwm = a.type == "pwm";
    law.input_name = std::string(pwm ? "pwm_" : "voltage_").append(name);
    law.unit = std::string(pwm ? "1" : "V");
    law.description = pwm ? std::string("PWM duty cycle (-1..1) of the motor of wheel ").append(name) : std::string("motor voltage of wheel ").append(name);
    law.gain = N * k / R * (pwm ? a.supply_voltage.value : ex(1));
    law.damping += N * N * k * k / R;
  } else {
    law.input_name = std::string("tau_").append(name);
    law.unit = std::string("N m");
    law.description = std::string("axle torque of wheel ").append(name);
    law.gain = 1;
  }
  law.plain = a.type == "torque" && !friction.present;
  return law;
}

ex axle_torque(const ex& gain, const ex& damping, const ex& coulomb, const ex& eps, const ex& u, const ex& rate) {
  ex t = gain * u;
  if (!damping.is_zero()) t -= damping * rate;
  if (!coulomb.is_zero()) t -= coulomb * GiNaC::tanh(rate / eps);
  return t;
}

}  // namespace omnigen
