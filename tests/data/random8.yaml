# Random layout, 8 wheels (tests only; fixed seed). Every number a parameter, so prepare() is exercised.
name: random8
surface: plane
parameters:
  m0: 8.139750
  I0: 0.925579
  cx: 0.011131
  cy: 0.039935
  x0: 0.282619
  y0: -0.053511
  b0: 111.3299deg
  g0: -45.5889deg
  r0: 0.07719
  mw0: 0.77045
  Ia0: 0.000388305
  Id0: 0.000623611
  x1: 0.264420
  y1: 0.292358
  b1: 156.6887deg
  g1: 49.7269deg
  r1: 0.05916
  mw1: 0.65543
  Ia1: 0.000717955
  Id1: 0.000155409
  x2: 0.015141
  y2: 0.214838
  b2: 183.1372deg
  g2: -41.2506deg
  r2: 0.07317
  mw2: 0.62615
  Ia2: 0.00171278
  Id2: 0.000842007
  x3: -0.171990
  y3: 0.186595
  b3: 197.2720deg
  g3: 41.1142deg
  r3: 0.07136
  mw3: 0.12888
  Ia3: 0.000431738
  Id3: 0.000101904
  x4: -0.303902
  y4: 0.089915
  b4: 216.7869deg
  g4: -13.9985deg
  r4: 0.05139
  mw4: 0.34474
  Ia4: 0.00178301
  Id4: 0.00030937
  x5: -0.231113
  y5: -0.261103
  b5: 319.6147deg
  g5: -9.1363deg
  r5: 0.03228
  mw5: 0.65564
  Ia5: 0.000776242
  Id5: 0.00025965
  x6: 0.051804
  y6: -0.203186
  b6: 400.7946deg
  g6: 37.2768deg
  r6: 0.06042
  mw6: 0.79752
  Ia6: 0.00126897
  Id6: 0.000146244
  x7: 0.183529
  y7: -0.135836
  b7: 384.2029deg
  g7: 45.1074deg
  r7: 0.07638
  mw7: 0.46208
  Ia7: 0.000271593
  Id7: 0.000567401
platform: {mass: m0, inertia: I0, com: [cx, cy]}
wheels:
  - {name: w0, position: [x0, y0], drive_angle: b0, roller_angle: g0, radius: r0, mass: mw0, inertia_axial: Ia0, inertia_diametral: Id0}
  - {name: w1, position: [x1, y1], drive_angle: b1, roller_angle: g1, radius: r1, mass: mw1, inertia_axial: Ia1, inertia_diametral: Id1}
  - {name: w2, position: [x2, y2], drive_angle: b2, roller_angle: g2, radius: r2, mass: mw2, inertia_axial: Ia2, inertia_diametral: Id2}
  - {name: w3, position: [x3, y3], drive_angle: b3, roller_angle: g3, radius: r3, mass: mw3, inertia_axial: Ia3, inertia_diametral: Id3}
  - {name: w4, position: [x4, y4], drive_angle: b4, roller_angle: g4, radius: r4, mass: mw4, inertia_axial: Ia4, inertia_diametral: Id4}
  - {name: w5, position: [x5, y5], drive_angle: b5, roller_angle: g5, radius: r5, mass: mw5, inertia_axial: Ia5, inertia_diametral: Id5}
  - {name: w6, position: [x6, y6], drive_angle: b6, roller_angle: g6, radius: r6, mass: mw6, inertia_axial: Ia6, inertia_diametral: Id6}
  - {name: w7, position: [x7, y7], drive_angle: b7, roller_angle: g7, radius: r7, mass: mw7, inertia_axial: Ia7, inertia_diametral: Id7}
