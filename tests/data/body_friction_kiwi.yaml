# kiwi3 with axle viscous friction per wheel and body friction: for this symmetric layout the centre of mass stays
# at O for every mass, so the masses stay in theta, and equal axle viscosities are an isotropic body drag, so one
# axle viscosity is a combination of the body's viscous coefficients (the base parameters say which).
name: body_friction_kiwi
surface: plane
parameters:
  m0: {value: 2.4, unit: kg}
  J0: {value: 0.03, unit: kg m^2}
  mw: {value: 0.2, unit: kg}
  Ja: {value: 9.0e-5, unit: kg m^2}
  r: {value: 0.03, unit: m}
  L: {value: 0.15, unit: m}
  b1: {value: 0.002, unit: N m s}
  b2: {value: 0.003, unit: N m s}
  b3: {value: 0.001, unit: N m s}
  F: {value: 5, unit: N}
  cv: {value: 2, unit: N s/m}
  Mz: {value: 0.3, unit: N m}
  cz: {value: 0.04, unit: N m s}
platform: {mass: m0, inertia: J0, friction: {coulomb: F, viscous: cv, yaw_coulomb: Mz, yaw_viscous: cz}}
wheels:
  - {name: w1, position: [L, 0], drive_angle: 90deg, radius: r, mass: mw, inertia_axial: Ja, friction: {viscous: b1}}
  - {name: w2, position: [-L/2, L*sqrt(3)/2], drive_angle: 210deg, radius: r, mass: mw, inertia_axial: Ja, friction: {viscous: b2}}
  - {name: w3, position: [-L/2, -L*sqrt(3)/2], drive_angle: 330deg, radius: r, mass: mw, inertia_axial: Ja, friction: {viscous: b3}}
