# Random layout, 5 wheels (tests only; fixed seed). Every number a parameter, so prepare() is exercised.
name: random5
surface: plane
parameters:
  m0: 13.299793
  I0: 0.456484
  cx: 0.015885
  cy: -0.011316
  x0: 0.317339
  y0: 0.057687
  b0: 101.0460deg
  g0: -32.9665deg
  r0: 0.06748
  mw0: 0.76068
  Ia0: 0.000626158
  Id0: 0.000299467
  x1: 0.107617
  y1: 0.325304
  b1: 143.4145deg
  g1: -13.3340deg
  r1: 0.06598
  mw1: 0.38411
  Ia1: 0.000715958
  Id1: 0.000473757
  x2: -0.194275
  y2: 0.192810
  b2: 251.8122deg
  g2: 13.0843deg
  r2: 0.07675
  mw2: 0.84476
  Ia2: 0.000645905
  Id2: 0.000319533
  x3: -0.241434
  y3: -0.302708
  b3: 338.1829deg
  g3: -1.2189deg
  r3: 0.07163
  mw3: 0.37962
  Ia3: 0.0011904
  Id3: 0.000392161
  x4: 0.083811
  y4: -0.296506
  b4: 399.8265deg
  g4: 18.1758deg
  r4: 0.03786
  mw4: 0.39484
  Ia4: 0.000592346
  Id4: 0.000361762
platform: {mass: m0, inertia: I0, com: [cx, cy]}
wheels:
  - {name: w0, position: [x0, y0], drive_angle: b0, roller_angle: g0, radius: r0, mass: mw0, inertia_axial: Ia0, inertia_diametral: Id0}
  - {name: w1, position: [x1, y1], drive_angle: b1, roller_angle: g1, radius: r1, mass: mw1, inertia_axial: Ia1, inertia_diametral: Id1}
  - {name: w2, position: [x2, y2], drive_angle: b2, roller_angle: g2, radius: r2, mass: mw2, inertia_axial: Ia2, inertia_diametral: Id2}
  - {name: w3, position: [x3, y3], drive_angle: b3, roller_angle: g3, radius: r3, mass: mw3, inertia_axial: Ia3, inertia_diametral: Id3}
  - {name: w4, position: [x4, y4], drive_angle: b4, roller_angle: g4, radius: r4, mass: mw4, inertia_axial: Ia4, inertia_diametral: Id4}
