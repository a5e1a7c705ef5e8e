# Body friction (platform.friction) on a vehicle whose centre of mass is off O and depends on the masses: three
# wheels of different masses, one Mecanum, the platform's CoM offset. Every coefficient a parameter with a unit
# (eps in mm/s: converted), for tests/emit/test_body_friction.cpp against the first-principles model.
name: body_friction3
surface: plane
parameters:
  m0: {value: 2.5, unit: kg}
  J0: {value: 0.03, unit: kg m^2}
  m1: {value: 0.4, unit: kg}
  m3: {value: 0.3, unit: kg}
  Fb: {value: 6.0, unit: N, description: Coulomb friction force of the body}
  cb: {value: 1.5, unit: N s/m, description: viscous friction of the body}
  Mb: {value: 0.4, unit: N m, description: Coulomb yaw moment of the body}
  czb: {value: 0.05, unit: N m s, description: viscous yaw friction of the body}
  v0: {value: 20, unit: mm/s, description: Coulomb smoothing speed}
platform:
  mass: m0
  inertia: J0
  com: [0.05, 0.02]
  friction: {coulomb: Fb, viscous: cb, yaw_coulomb: Mb, yaw_viscous: czb, eps: v0, eps_yaw: 0.05}
wheels:
  - {name: w1, position: [0, 0.16], drive_angle: 180deg, radius: 0.05, mass: m1, inertia_axial: 0.0005, inertia_diametral: 0.00026}
  - {name: w2, position: [-0.14, -0.08], drive_angle: -60deg, roller_angle: 45deg, radius: 0.05, mass: m1,
     inertia_axial: 0.0005, inertia_diametral: 0.00026}
  - {name: w3, position: [0.13, -0.075], drive_angle: 60deg, radius: 0.04, mass: m3, inertia_axial: 0.00024,
     inertia_diametral: 0.000125}
