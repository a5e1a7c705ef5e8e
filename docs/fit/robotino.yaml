# Festo Robotino v2 (data/real/robotino_tpu/SOURCE.md, upstream scripts/utils/get_robot_parameters.m):
# three omniwheels at delta_i = 60, 180, 300 deg, R = 0.125 m from the centre, radius r = 0.040 m, drive direction
# tangent (counter-clockwise, delta_i + 90 deg), so that rate_i = (-sin(delta_i) vx + cos(delta_i) vy + R omega) / r
# as upstream. Motors: current-controlled view, axle torque = gear * kt * i with kt = 0.0514 N m/A at the motor
# (data sheet, held fixed: with every other parameter free, kt only scales them all) and gear 16.
# Starting values: mass 12.4 kg (uniform_load.csv, unsaturated rows 12.2-12.6 kg), yaw inertia of a 12.4 kg disc
# of radius 0.185 m (0.21 kg m^2), Ja = rotor 1.0448e-5 kg m^2 x 16^2 + a wheel of ~0.3 kg (2.9e-3 kg m^2),
# friction from the steady currents of the gray_surface runs (about 1 A at every speed: Coulomb ~0.8 N m at the
# wheel, little viscous); eps = 0.2 rad/s at the wheel (about one quantum, 2.8 rad/s / 16, of the logged speed).
name: robotino
surface: plane
parameters:
  m0: {value: 12.4, unit: kg, description: total mass}
  J0: {value: 0.21, unit: kg m^2, description: yaw inertia}
  Ja: {value: 2.9e-3, unit: kg m^2, description: wheel + rotor (x gear^2) axial inertia at the wheel}
  R: {value: 0.125, unit: m, description: centre to wheel}
  r: {value: 0.040, unit: m, description: wheel radius}
  kt: {value: 0.0514, unit: N m/A, description: motor torque constant (motor side)}
  gear: {value: 16, description: gear ratio}
  b: {value: 0.02, unit: N m s, description: viscous friction at the wheel axle}
  cf: {value: 0.8, unit: N m, description: Coulomb friction at the wheel axle}
platform: {mass: m0, inertia: J0}
wheels:
  - {name: w1, position: [R*cos(60deg), R*sin(60deg)], drive_angle: 150deg, radius: r, inertia_axial: Ja,
     friction: {viscous: b, coulomb: cf, eps: 0.2}, actuator: {type: current, torque_constant: kt, gear_ratio: gear}}
  - {name: w2, position: [R*cos(180deg), R*sin(180deg)], drive_angle: 270deg, radius: r, inertia_axial: Ja,
     friction: {viscous: b, coulomb: cf, eps: 0.2}, actuator: {type: current, torque_constant: kt, gear_ratio: gear}}
  - {name: w3, position: [R*cos(300deg), R*sin(300deg)], drive_angle: 30deg, radius: r, inertia_axial: Ja,
     friction: {viscous: b, coulomb: cf, eps: 0.2}, actuator: {type: current, torque_constant: kt, gear_ratio: gear}}
