# sphere_random3.yaml with body friction (vehicle.friction, every coefficient a parameter; the
# vehicle's totals about the centre, so that the centre of mass is (cx, cy, cz) itself) and viscous axle friction on w0, for
# tests/emit/test_sphere_body_friction.cpp (Newton-Euler with the same forces, Jacobians, the energy balance).
name: sphere_body_friction3
surface: {sphere: {radius: R, side: inside, gravity: g}}
parameters:
  F: {value: 6, unit: N, description: Coulomb friction force of the body}
  cv: {value: 1.5, unit: N s/m, description: viscous friction of the body}
  Mz: {value: 0.4, unit: N m, description: Coulomb friction moment about the radius through the centre of mass}
  czb: {value: 0.05, unit: N m s, description: viscous friction moment}
  v0: {value: 0.05, unit: m/s, description: Coulomb smoothing speed}
  w0: {value: 0.1, unit: rad/s, description: Coulomb smoothing turn rate}
  c0: {value: 0.004, unit: N m s, description: viscous axle friction of w0}
  R: 0.4666
  h: 0.0881
  I11: 0.3685
  I22: 0.3802
  I33: 0.38129
  I12: -0.004345
  I13: -0.004868
  I23: 0.003375
  m: 3.1134
  cx: -0.01594
  cy: 0.02974
  cz: -0.00297
  g: 9.81
  x0: 0.298897545236221
  y0: 0.071529786884518
  z0: -0.220920793589052
  ax0: -0.147901159314139
  ay0: 0.981957466423544
  az0: 0.117833701497438
  gam0: -31.4445deg
  mw0: 0.3539
  Ia0: 0.0018021
  Id0: 0.0006185
  x1: -0.209461622760122
  y1: 0.25274553632088
  z1: -0.188435061654054
  ax1: -0.55105084816494
  ay1: -0.741730418315192
  az1: -0.382333557620399
  gam1: 23.2407deg
  mw1: 0.3364
  Ia1: 0.0009519
  Id1: 0.0002248
  x2: -0.081395539198903
  y2: -0.295930055572651
  z2: -0.221500380151564
  ax2: 0.903735176065567
  ay2: -0.386439340755046
  az2: 0.1841938312174
  gam2: 34.0932deg
  mw2: 0.3857
  Ia2: 0.0018816
  Id2: 0.000516
vehicle: {mass: m, inertia: [[I11, I12, I13], [I12, I22, I23], [I13, I23, I33]], com: [cx, cy, cz],
          friction: {coulomb: F, viscous: cv, yaw_coulomb: Mz, yaw_viscous: czb, eps: v0, eps_yaw: w0}}
wheels:
  - {name: w0, position: [x0, y0, z0], axle: [ax0, ay0, az0], roller_angle: gam0, radius: h, mass: mw0, inertia_axial: Ia0, inertia_diametral: Id0,
     friction: {viscous: c0}}
  - {name: w1, position: [x1, y1, z1], axle: [ax1, ay1, az1], roller_angle: gam1, radius: h, mass: mw1, inertia_axial: Ia1, inertia_diametral: Id1}
  - {name: w2, position: [x2, y2, z2], axle: [ax2, ay2, az2], roller_angle: gam2, radius: h, mass: mw2, inertia_axial: Ia2, inertia_diametral: Id2}
