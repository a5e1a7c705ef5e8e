# Random layout, 7 wheels (tests only; fixed seed). Every number a parameter, so prepare() is exercised.
name: random7
surface: plane
parameters:
  m0: 10.548981
  I0: 0.832336
  cx: -0.044347
  cy: -0.023246
  x0: 0.342457
  y0: 0.042396
  b0: 121.5102deg
  g0: 19.7177deg
  r0: 0.07464
  mw0: 0.37147
  Ia0: 0.00163652
  Id0: 0.000276258
  x1: 0.118839
  y1: 0.268458
  b1: 121.0885deg
  g1: 9.3857deg
  r1: 0.05006
  mw1: 0.73718
  Ia1: 0.000299934
  Id1: 0.000393544
  x2: -0.112319
  y2: 0.256732
  b2: 214.8318deg
  g2: -41.4401deg
  r2: 0.07666
  mw2: 0.46017
  Ia2: 0.000722789
  Id2: 0.000521162
  x3: -0.248223
  y3: 0.155077
  b3: 225.0282deg
  g3: -38.0833deg
  r3: 0.05370
  mw3: 0.82744
  Ia3: 0.0018522
  Id3: 0.000503592
  x4: -0.263225
  y4: -0.191480
  b4: 292.6004deg
  g4: 34.6619deg
  r4: 0.06403
  mw4: 0.39345
  Ia4: 0.00155101
  Id4: 0.00080286
  x5: -0.050189
  y5: -0.293029
  b5: 383.2925deg
  g5: -0.0372deg
  r5: 0.04393
  mw5: 0.35089
  Ia5: 0.00128044
  Id5: 0.000798608
  x6: 0.212577
  y6: -0.270798
  b6: 401.7144deg
  g6: -28.5800deg
  r6: 0.06305
  mw6: 0.10373
  Ia6: 0.000383622
  Id6: 0.000604974
platform: {mass: m0, inertia: I0, com: [cx, cy]}
wheels:
  - {name: w0, position: [x0, y0], drive_angle: b0, roller_angle: g0, radius: r0, mass: mw0, inertia_axial: Ia0, inertia_diametral: Id0}
  - {name: w1, position: [x1, y1], drive_angle: b1, roller_angle: g1, radius: r1, mass: mw1, inertia_axial: Ia1, inertia_diametral: Id1}
  - {name: w2, position: [x2, y2], drive_angle: b2, roller_angle: g2, radius: r2, mass: mw2, inertia_axial: Ia2, inertia_diametral: Id2}
  - {name: w3, position: [x3, y3], drive_angle: b3, roller_angle: g3, radius: r3, mass: mw3, inertia_axial: Ia3, inertia_diametral: Id3}
  - {name: w4, position: [x4, y4], drive_angle: b4, roller_angle: g4, radius: r4, mass: mw4, inertia_axial: Ia4, inertia_diametral: Id4}
  - {name: w5, position: [x5, y5], drive_angle: b5, roller_angle: g5, radius: r5, mass: mw5, inertia_axial: Ia5, inertia_diametral: Id5}
  - {name: w6, position: [x6, y6], drive_angle: b6, roller_angle: g6, radius: r6, mass: mw6, inertia_axial: Ia6, inertia_diametral: Id6}
