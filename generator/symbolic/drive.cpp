#include "symbolic/drive.hpp"

namespace omnigen {

using GiNaC::ex;

AxleTorqueLaw axle_torque_law(const WheelSpec& w) {
  AxleTorqueLaw law;
  const ActuatorSpec& a = w.actuator;
  const ex k = a.torque_constant.value, N = a.gear_ratio.value, R = a.resistance.value;
  law.damping = w.friction.viscous.value;
  law.coulomb = w.friction.coulomb.value;
  law.eps = w.friction.eps.value;
  if (a.type == "current") {
    law.input_name = "current_" + w.name;
    law.unit = "A";
    law.description = "motor current of wheel " + w.name;
    law.gain = N * k;
  } else if (a.type == "voltage" || a.type == "pwm") {
    // Armature current (V - k N rate) / R (inductance neglected: electrical time constants are ms), torque N k i.
    const bool pwm = a.type == "pwm";
    law.input_name = (pwm ? "pwm_" : "voltage_") + w.name;
    law.unit = pwm ? "1" : "V";
    law.description = pwm ? "PWM duty cycle (-1..1) of the motor of wheel " + w.name : "motor voltage of wheel " + w.name;
    law.gain = N * k / R * (pwm ? a.supply_voltage.value : ex(1));
    law.damping += N * N * k * k / R;
  } else {
    law.input_name = "tau_" + w.name;
    law.unit = "N m";
    law.description = "axle torque of wheel " + w.name;
    law.gain = 1;
  }
  law.plain = a.type == "torque" && !w.friction.present;
  return law;
}

ex axle_torque(const ex& gain, const ex& damping, const ex& coulomb, const ex& eps, const ex& u, const ex& rate) {
  ex t = gain * u;
  if (!damping.is_zero()) t -= damping * rate;
  if (!coulomb.is_zero()) t -= coulomb * GiNaC::tanh(rate / eps);
  return t;
}

}  // namespace omnigen
