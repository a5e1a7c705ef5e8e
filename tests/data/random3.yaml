# Random layout, 3 wheels (tests only; fixed seed). Every number a parameter, so prepare() is exercised.
name: random3
surface: plane
parameters:
  m0: 7.701125
  I0: 0.443357
  cx: -0.040064
  cy: 0.038616
  x0: 0.386662
  y0: 0.043958
  b0: 107.5774deg
  g0: -4.1624deg
  r0: 0.04833
  mw0: 0.51791
  Ia0: 0.00153403
  Id0: 0.000543264
  x1: -0.169740
  y1: 0.195562
  b1: 188.8091deg
  g1: 27.4509deg
  r1: 0.05457
  mw1: 0.69396
  Ia1: 0.00174059
  Id1: 0.000379926
  x2: -0.249027
  y2: -0.258519
  b2: 329.2943deg
  g2: -3.3070deg
  r2: 0.04881
  mw2: 0.93856
  Ia2: 0.00184923
  Id2: 0.000841265
platform: {mass: m0, inertia: I0, com: [cx, cy]}
wheels:
  - {name: w0, position: [x0, y0], drive_angle: b0, roller_angle: g0, radius: r0, mass: mw0, inertia_axial: Ia0, inertia_diametral: Id0}
  - {name: w1, position: [x1, y1], drive_angle: b1, roller_angle: g1, radius: r1, mass: mw1, inertia_axial: Ia1, inertia_diametral: Id1}
  - {name: w2, position: [x2, y2], drive_angle: b2, roller_angle: g2, radius: r2, mass: mw2, inertia_axial: Ia2, inertia_diametral: Id2}
