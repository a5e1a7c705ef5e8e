# docs/fit/robotino.yaml with friction of the body on the floor (platform.friction, docs/fit.md "Festo Robotino
# v2"): the gray_surface currents say the drag is a speed-independent force of the body (~40 N), each wheel's
# current its kinematic share of it. The axle friction stays, at the no-load values the dc_motor_model_identification
# runs give (about 0.1 N m + 0.01 N m s x rate at the wheel). Start values: F = 40 N (0.33 m g), no viscous or yaw
# friction (the gray_surface runs do not turn: yaw friction is not identifiable from them), eps 0.02 m/s (the
# logged speeds are 0.07-0.27 m/s).
name: robotino_body
surface: plane
parameters:
  m0: {value: 12.4, unit: kg, description: total mass}
  J0: {value: 0.21, unit: kg m^2, description: yaw inertia}
  Ja: {value: 2.9e-3, unit: kg m^2, description: wheel + rotor (x gear^2) axial inertia at the wheel}
  R: {value: 0.125, unit: m, description: centre to wheel}
  r: {value: 0.040, unit: m, description: wheel radius}
  kt: {value: 0.0514, unit: N m/A, description: motor torque constant (motor side)}
  gear: {value: 16, description: gear ratio}
  b: {value: 0.01, unit: N m s, description: viscous friction at the wheel axle}
  cf: {value: 0.1, unit: N m, description: Coulomb friction at the wheel axle}
  F: {value: 40, unit: N, description: Coulomb friction force of the body on the floor}
  cv: {value: 0, unit: N s/m, description: viscous friction of the body}
  Mz: {value: 0, unit: N m, description: Coulomb friction moment of the body about z}
  cz: {value: 0, unit: N m s, description: viscous yaw friction of the body}
  v0: {value: 0.02, unit: m/s, description: Coulomb smoothing speed of the body}
platform: {mass: m0, inertia: J0, friction: {coulomb: F, viscous: cv, yaw_coulomb: Mz, yaw_viscous: cz, eps: v0}}
wheels:
  - {name: w1, position: [R*cos(60deg), R*sin(60deg)], drive_angle: 150deg, radius: r, inertia_axial: Ja,
     friction: {viscous: b, coulomb: cf, eps: 0.2}, actuator: {type: current, torque_constant: kt, gear_ratio: gear}}
  - {name: w2, position: [R*cos(180deg), R*sin(180deg)], drive_angle: 270deg, radius: r, inertia_axial: Ja,
     friction: {viscous: b, coulomb: cf, eps: 0.2}, actuator: {type: current, torque_constant: kt, gear_ratio: gear}}
  - {name: w3, position: [R*cos(300deg), R*sin(300deg)], drive_angle: 30deg, radius: r, inertia_axial: Ja,
     friction: {viscous: b, coulomb: cf, eps: 0.2}, actuator: {type: current, torque_constant: kt, gear_ratio: gear}}
