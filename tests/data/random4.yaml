# Random layout, 4 wheels (tests only; fixed seed). Every number a parameter, so prepare() is exercised.
name: random4
surface: plane
parameters:
  m0: 10.886635
  I0: 0.391203
  cx: -0.039718
  cy: -0.048778
  x0: 0.229828
  y0: -0.033312
  b0: 75.6542deg
  g0: 34.9361deg
  r0: 0.05549
  mw0: 0.97078
  Ia0: 0.00158347
  Id0: 0.000581596
  x1: 0.024639
  y1: 0.269223
  b1: 156.2614deg
  g1: 20.1864deg
  r1: 0.06303
  mw1: 0.27792
  Ia1: 0.000834465
  Id1: 0.000855662
  x2: -0.375335
  y2: 0.096468
  b2: 290.7475deg
  g2: 13.9240deg
  r2: 0.07153
  mw2: 0.84101
  Ia2: 0.00194019
  Id2: 0.00030334
  x3: 0.069549
  y3: -0.225010
  b3: 347.5802deg
  g3: 4.4508deg
  r3: 0.05594
  mw3: 0.88600
  Ia3: 0.00178968
  Id3: 0.000402804
platform: {mass: m0, inertia: I0, com: [cx, cy]}
wheels:
  - {name: w0, position: [x0, y0], drive_angle: b0, roller_angle: g0, radius: r0, mass: mw0, inertia_axial: Ia0, inertia_diametral: Id0}
  - {name: w1, position: [x1, y1], drive_angle: b1, roller_angle: g1, radius: r1, mass: mw1, inertia_axial: Ia1, inertia_diametral: Id1}
  - {name: w2, position: [x2, y2], drive_angle: b2, roller_angle: g2, radius: r2, mass: mw2, inertia_axial: Ia2, inertia_diametral: Id2}
  - {name: w3, position: [x3, y3], drive_angle: b3, roller_angle: g3, radius: r3, mass: mw3, inertia_axial: Ia3, inertia_diametral: Id3}
