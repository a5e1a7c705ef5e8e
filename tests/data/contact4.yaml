# Contact-force test vehicle (tests/emit/test_contact.cpp): a Mecanum rectangle at (+-a, +-b) with an offset,
# raised platform CoM and massive wheels: four wheels, so the loads are those of equal vertical wheel stiffnesses.
name: contact4
surface: {plane: {gravity: 9.81}}
parameters:
  m0: 8.5
  J0: 0.33
  hc: 0.11
  cx: 0.04
  cy: 0.025
  a: 0.22
  b: 0.17
  rw: 0.04
  mw: 0.3
  Ia: 2.4e-4
  Id: 1.3e-4
platform: {mass: m0, inertia: J0, com: [cx, cy], com_height: hc}
wheels:
  - {name: fl, position: [a, b], drive_angle: 0deg, roller_angle: -45deg, radius: rw, mass: mw, inertia_axial: Ia, inertia_diametral: Id, mu: 0.6}
  - {name: fr, position: [a, -b], drive_angle: 0deg, roller_angle: 45deg, radius: rw, mass: mw, inertia_axial: Ia, inertia_diametral: Id, mu: 0.6}
  - {name: rl, position: [-a, b], drive_angle: 0deg, roller_angle: 45deg, radius: rw, mass: mw, inertia_axial: Ia, inertia_diametral: Id, mu: 0.6}
  - {name: rr, position: [-a, -b], drive_angle: 0deg, roller_angle: -45deg, radius: rw, mass: mw, inertia_axial: Ia, inertia_diametral: Id}
