# kiwi3 (specs/kiwi3.yaml) driven by PWM into geared DC motors, with axle friction.
name: kiwi3_pwm
surface: plane
parameters:
  m0: {value: 2.4, unit: kg}
  J0: {value: 0.03, unit: kg m^2}
  mw: {value: 0.2, unit: kg}
  Ja: {value: 9.0e-5, unit: kg m^2}
  Jd: {value: 5.0e-5, unit: kg m^2}
  r: {value: 0.03, unit: m}
  L: {value: 0.15, unit: m}
  b: {value: 0.002, unit: N m s}
  cf: {value: 0.01, unit: N m}
  kt: {value: 0.02, unit: N m/A, description: motor torque constant = back-EMF constant}
  Ra: {value: 1.5, unit: Ohm}
  N: {value: 10, unit: 1, description: gear ratio}
  Vs: {value: 12, unit: V}
platform: {mass: m0, inertia: J0}
wheels:
  - {name: w1, position: [L, 0], drive_angle: 90deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd,
     friction: {viscous: b, coulomb: cf}, actuator: {type: pwm, torque_constant: kt, resistance: Ra, gear_ratio: N, supply_voltage: Vs}}
  - {name: w2, position: [-L/2, L*sqrt(3)/2], drive_angle: 210deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd,
     friction: {viscous: b, coulomb: cf}, actuator: {type: pwm, torque_constant: kt, resistance: Ra, gear_ratio: N, supply_voltage: Vs}}
  - {name: w3, position: [-L/2, -L*sqrt(3)/2], drive_angle: 330deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd,
     friction: {viscous: b, coulomb: cf}, actuator: {type: pwm, torque_constant: kt, resistance: Ra, gear_ratio: N, supply_voltage: Vs}}
