# The Fig. 8b vehicle (specs/sphere_fig8b.yaml) with R, h and every coordinate of every wheel position a parameter,
# for the determinism test (GiNaC's term order must not reach the header) and the Newton-Euler check.
name: sphere_symbolic
surface: {sphere: {radius: R, side: inside, gravity: g}}
parameters:
  R: 0.2
  h: 0.1
  x1: 0.06
  y1: 0
  z1: 0.08
  x2: -0.06
  y2: 0
  z2: 0.08
  x3: 0
  y3: 0.05
  z3: 0.086602540378443865
  J: 1.5e-3
  I11: 0.06
  I22: 0.05
  I23: 0.006
  I33: 0.04
  m: 2
  r0: -0.05
  g: 9.81
vehicle: {mass: m, inertia: [[I11, 0, 0], [0, I22, I23], [0, I23, I33]], com: [0, 0, r0]}
wheels:
  - {name: w1, position: [x1, y1, z1], axle: [-z1, 0, x1], roller_axis: [0, 1, 0], radius: h, inertia_axial: J}
  - {name: w2, position: [x2, y2, z2], axle: [-z2, 0, x2], roller_axis: [0, 1, 0], radius: h, inertia_axial: J}
  - {name: w3, position: [x3, y3, z3], axle: [0, z3, -y3], roller_axis: [1, 0, 0], radius: h, inertia_axial: J}
