# The MaverickST kiwi robot (data/real/maverickst_kiwi3/SOURCE.md): three omniwheels at 150, 270 and
# 30 deg, 0.08 m from the centre, radius 0.025 m, drive directions tangent (counter-clockwise), total mass
# 3.178 kg (on the platform), PWM into DC motors from a 6S LiPo (22.2 V); torque constant = back-EMF constant
# at the wheel (gear included). Starting values: the authors' (Ra ~1.5 Ohm, K ~0.5 V s/rad, Iz ~0.02 kg m^2).
name: maverick_kiwi3
surface: plane
parameters:
  m0: {value: 3.178, unit: kg, description: total mass}
  J0: {value: 0.02, unit: kg m^2, description: yaw inertia}
  Ja: {value: 1.0e-4, unit: kg m^2, description: wheel + rotor axial inertia at the wheel}
  d: {value: 0.08, unit: m}
  r: {value: 0.025, unit: m}
  kt: {value: 0.5, unit: V s/rad, description: torque / back-EMF constant at the wheel}
  Ra: {value: 1.5, unit: Ohm}
  Vs: {value: 22.2, unit: V}
  b: {value: 0.0, unit: N m s}
  cf: {value: 0.05, unit: N m}
platform: {mass: m0, inertia: J0}
wheels:
  - {name: w1, position: [d*cos(150deg), d*sin(150deg)], drive_angle: 240deg, radius: r, inertia_axial: Ja,
     friction: {viscous: b, coulomb: cf, eps: 0.5}, actuator: {type: pwm, torque_constant: kt, resistance: Ra, supply_voltage: Vs}}
  - {name: w2, position: [d*cos(270deg), d*sin(270deg)], drive_angle: 0deg, radius: r, inertia_axial: Ja,
     friction: {viscous: b, coulomb: cf, eps: 0.5}, actuator: {type: pwm, torque_constant: kt, resistance: Ra, supply_voltage: Vs}}
  - {name: w3, position: [d*cos(30deg), d*sin(30deg)], drive_angle: 120deg, radius: r, inertia_axial: Ja,
     friction: {viscous: b, coulomb: cf, eps: 0.5}, actuator: {type: pwm, torque_constant: kt, resistance: Ra, supply_voltage: Vs}}
