# Contact-force test vehicle (tests/emit/test_contact.cpp): three wheels in an irregular triangle, an offset and
# raised platform CoM, wheels with mass, rollers of different angles, gravity not 9.81, a friction coefficient.
name: contact3
surface: {plane: {gravity: g}}
parameters:
  g: 9.7
  m0: 6.2
  J0: 0.21
  hc: 0.14
  cx: 0.031
  cy: -0.022
  rw: 0.05
  mw: 0.42
  Ia: 4.1e-4
  Id: 2.3e-4
  mu_r: 0.65
platform: {mass: m0, inertia: J0, com: [cx, cy], com_height: hc}
wheels:
  - {name: a, position: [0.24, 0.03], drive_angle: 95deg, roller_angle: 0deg, radius: rw, mass: mw,
     inertia_axial: Ia, inertia_diametral: Id, mu: mu_r}
  - {name: b, position: [-0.11, 0.21], drive_angle: 200deg, roller_angle: 30deg, radius: rw, mass: mw,
     inertia_axial: Ia, inertia_diametral: Id, mu: mu_r}
  - {name: c, position: [-0.14, -0.19], drive_angle: 335deg, roller_angle: -20deg, radius: 1.2*rw, mass: 1.3*mw,
     inertia_axial: 1.5*Ia, inertia_diametral: Id, mu: 0.8}
