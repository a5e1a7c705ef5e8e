# sphere_random4.yaml with body friction (vehicle.friction, every coefficient a parameter; the
# vehicle's totals about the centre, so that the centre of mass is (cx, cy, cz) itself) and viscous axle friction on w0, for
# tests/emit/test_sphere_body_friction.cpp (Newton-Euler with the same forces, Jacobians, the energy balance).
name: sphere_body_friction4
surface: {sphere: {radius: R, side: outside, gravity: g}}
parameters:
  F: {value: 6, unit: N, description: Coulomb friction force of the body}
  cv: {value: 1.5, unit: N s/m, description: viscous friction of the body}
  Mz: {value: 0.4, unit: N m, description: Coulomb friction moment about the radius through the centre of mass}
  czb: {value: 0.05, unit: N m s, description: viscous friction moment}
  v0: {value: 0.05, unit: m/s, description: Coulomb smoothing speed}
  w0: {value: 0.1, unit: rad/s, description: Coulomb smoothing turn rate}
  c0: {value: 0.004, unit: N m s, description: viscous axle friction of w0}
  R: 0.4652
  h: 0.0572
  I11: 0.6698
  I22: 0.65775
  I33: 0.65333
  I12: -0.000984
  I13: 0.00418
  I23: 0.003005
  m: 5.5525
  cx: -0.01668
  cy: 0.0022
  cz: -0.02233
  g: 9.81
  x0: 0.46772391165215
  y0: -0.108786131720125
  z0: 0.205673722225722
  ax0: 0.329469750786963
  ay0: 0.904485127528814
  az0: -0.270843750888888
  gam0: 38.4728deg
  mw0: 0.4316
  Ia0: 0.00171
  Id0: 0.0008404
  x1: 0.096763542236311
  y1: 0.445194585198281
  z1: 0.255617601514474
  ax1: -0.98233687608754
  ay1: 0.147125579983438
  az1: 0.115621475484056
  gam1: 20.8705deg
  mw1: 0.4419
  Ia1: 0.0018201
  Id1: 0.0002694
  x2: -0.398205230494696
  y2: -0.029480475176488
  z2: 0.336846041968782
  ax2: 0.077839096667593
  ay2: -0.996954545095218
  az2: 0.004765505635361
  gam2: -28.9989deg
  mw2: 0.2894
  Ia2: 0.000634
  Id2: 0.0009477
  x3: 0.106086935101836
  y3: -0.406710386612316
  z3: 0.31021602734604
  ax3: 0.977654867979424
  ay3: 0.127572494324713
  az3: -0.167081470570214
  gam3: 36.7983deg
  mw3: 0.3289
  Ia3: 0.0018235
  Id3: 0.0008784
vehicle: {mass: m, inertia: [[I11, I12, I13], [I12, I22, I23], [I13, I23, I33]], com: [cx, cy, cz],
          friction: {coulomb: F, viscous: cv, yaw_coulomb: Mz, yaw_viscous: czb, eps: v0, eps_yaw: w0}}
wheels:
  - {name: w0, position: [x0, y0, z0], axle: [ax0, ay0, az0], roller_angle: gam0, radius: h, mass: mw0, inertia_axial: Ia0, inertia_diametral: Id0,
     friction: {viscous: c0}}
  - {name: w1, position: [x1, y1, z1], axle: [ax1, ay1, az1], roller_angle: gam1, radius: h, mass: mw1, inertia_axial: Ia1, inertia_diametral: Id1}
  - {name: w2, position: [x2, y2, z2], axle: [ax2, ay2, az2], roller_angle: gam2, radius: h, mass: mw2, inertia_axial: Ia2, inertia_diametral: Id2}
  - {name: w3, position: [x3, y3, z3], axle: [ax3, ay3, az3], roller_angle: gam3, radius: h, mass: mw3, inertia_axial: Ia3, inertia_diametral: Id3}
