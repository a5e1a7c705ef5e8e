# contact4 (tests/data/contact4.yaml) with viscous and Coulomb friction on the front axles: with four wheels the
# minimum-norm torques shift part of the friction into the constraint torques, so the ground forces are not
# quadratic in the speed, which time scaling refuses (tests/runtime/test_time_scaling.cpp).
name: contact4_friction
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
  bv: 0.004
  cf: 0.02
platform: {mass: m0, inertia: J0, com: [cx, cy], com_height: hc}
wheels:
  - {name: fl, position: [a, b], drive_angle: 0deg, roller_angle: -45deg, radius: rw, mass: mw, inertia_axial: Ia, inertia_diametral: Id, mu: 0.6, friction: {viscous: bv, coulomb: cf}}
  - {name: fr, position: [a, -b], drive_angle: 0deg, roller_angle: 45deg, radius: rw, mass: mw, inertia_axial: Ia, inertia_diametral: Id, mu: 0.6, friction: {viscous: bv, coulomb: cf}}
  - {name: rl, position: [-a, b], drive_angle: 0deg, roller_angle: 45deg, radius: rw, mass: mw, inertia_axial: Ia, inertia_diametral: Id, mu: 0.6}
  - {name: rr, position: [-a, -b], drive_angle: 0deg, roller_angle: -45deg, radius: rw, mass: mw, inertia_axial: Ia, inertia_diametral: Id}
