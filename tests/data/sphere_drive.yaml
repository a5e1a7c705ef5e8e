# The Fig. 8b vehicle (specs/sphere_fig8b.yaml: the same geometry, the same parameters in the same order) with the
# plane's drive keys on its wheels (issue 18): viscous and Coulomb axle friction, and a PWM, a voltage and a
# current actuator. With gravity and a low centre of mass, for tests/emit/test_sphere_drive.cpp.
name: sphere_drive
surface: {sphere: {radius: R, side: inside, gravity: g}}
parameters:
  R: {value: 0.2, unit: m, description: sphere radius}
  h: {value: 0.1, unit: m, description: wheel radius (2h = R)}
  a: {value: 0.06, unit: m}
  b: {value: 0.05, unit: m}
  J: {value: 1.5e-3, unit: kg m^2, description: wheel axial inertia}
  I11: {value: 0.06, unit: kg m^2}
  I22: {value: 0.05, unit: kg m^2}
  I23: {value: 0.006, unit: kg m^2}
  I33: {value: 0.04, unit: kg m^2}
  m: {value: 2, unit: kg}
  r0: {value: -0.05, unit: m}
  g: {value: 9.81, unit: m/s^2}
  c1: {value: 0.004, unit: N m s, description: viscous axle friction of w1}
  c2: {value: 0.002, unit: N m s}
  c3: {value: 0.003, unit: N m s}
  f3: {value: 0.001, unit: N m, description: Coulomb axle friction of w3}
  kt: {value: 0.02, unit: N m/A, description: motor torque constant}
  Rm: {value: 2.5, unit: Ohm, description: armature resistance}
vehicle:
  mass: m
  inertia: [[I11, 0, 0], [0, I22, I23], [0, I23, I33]]
  com: [0, 0, r0]
wheels:
  - {name: w1, position: [a, 0, sqrt((R - h)^2 - a^2)], axle: [-sqrt((R - h)^2 - a^2), 0, a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J,
     friction: {viscous: c1}, actuator: {type: pwm, torque_constant: kt, resistance: Rm, gear_ratio: 16, supply_voltage: 12}}
  - {name: w2, position: [-a, 0, sqrt((R - h)^2 - a^2)], axle: [-sqrt((R - h)^2 - a^2), 0, -a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J,
     friction: {viscous: c2}, actuator: {type: voltage, torque_constant: kt, resistance: Rm, gear_ratio: 9}}
  - {name: w3, position: [0, b, sqrt((R - h)^2 - b^2)], axle: [0, sqrt((R - h)^2 - b^2), -b], roller_axis: [1, 0, 0], radius: h, inertia_axial: J,
     friction: {viscous: c3, coulomb: f3, eps: 0.05}, actuator: {type: current, torque_constant: kt, gear_ratio: 4}}
