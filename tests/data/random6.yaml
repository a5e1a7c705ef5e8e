# Random layout, 6 wheels (tests only; fixed seed). Every number a parameter, so prepare() is exercised.
name: random6
surface: plane
parameters:
  m0: 14.076570
  I0: 0.584148
  cx: -0.010446
  cy: -0.029692
  x0: 0.364715
  y0: -0.008356
  b0: 127.4884deg
  g0: 41.7228deg
  r0: 0.05615
  mw0: 0.43998
  Ia0: 0.000272611
  Id0: 0.000486359
  x1: 0.119977
  y1: 0.266525
  b1: 185.0454deg
  g1: -32.3931deg
  r1: 0.07314
  mw1: 0.96472
  Ia1: 0.00173287
  Id1: 0.000966981
  x2: -0.076712
  y2: 0.202494
  b2: 195.0222deg
  g2: -16.6992deg
  r2: 0.06776
  mw2: 0.51566
  Ia2: 0.000299339
  Id2: 0.000688809
  x3: -0.291563
  y3: -0.051125
  b3: 300.5170deg
  g3: -23.4199deg
  r3: 0.05581
  mw3: 0.43145
  Ia3: 0.00174296
  Id3: 0.000118139
  x4: -0.141901
  y4: -0.294976
  b4: 366.9010deg
  g4: -17.3594deg
  r4: 0.03098
  mw4: 0.33351
  Ia4: 0.000649777
  Id4: 0.000371426
  x5: 0.171448
  y5: -0.301679
  b5: 367.6944deg
  g5: -12.5819deg
  r5: 0.03767
  mw5: 0.70881
  Ia5: 0.000256101
  Id5: 0.000994333
platform: {mass: m0, inertia: I0, com: [cx, cy]}
wheels:
  - {name: w0, position: [x0, y0], drive_angle: b0, roller_angle: g0, radius: r0, mass: mw0, inertia_axial: Ia0, inertia_diametral: Id0}
  - {name: w1, position: [x1, y1], drive_angle: b1, roller_angle: g1, radius: r1, mass: mw1, inertia_axial: Ia1, inertia_diametral: Id1}
  - {name: w2, position: [x2, y2], drive_angle: b2, roller_angle: g2, radius: r2, mass: mw2, inertia_axial: Ia2, inertia_diametral: Id2}
  - {name: w3, position: [x3, y3], drive_angle: b3, roller_angle: g3, radius: r3, mass: mw3, inertia_axial: Ia3, inertia_diametral: Id3}
  - {name: w4, position: [x4, y4], drive_angle: b4, roller_angle: g4, radius: r4, mass: mw4, inertia_axial: Ia4, inertia_diametral: Id4}
  - {name: w5, position: [x5, y5], drive_angle: b5, roller_angle: g5, radius: r5, mass: mw5, inertia_axial: Ia5, inertia_diametral: Id5}
