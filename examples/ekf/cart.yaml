# A small Mecanum cart (X layout) for the EKF example: four wheels with rollers at +-45deg.
name: cart
surface: plane
parameters:
  m0: {value: 6.0, unit: kg, description: platform mass}
  J0: {value: 0.12, unit: kg m^2, description: platform yaw inertia about its centre of mass}
  mw: {value: 0.3, unit: kg, description: wheel mass}
  Ja: {value: 4.0e-4, unit: kg m^2, description: wheel axial inertia}
  Jd: {value: 2.0e-4, unit: kg m^2, description: wheel diametral inertia}
  r: {value: 0.04, unit: m, description: wheel radius}
  a: {value: 0.2, unit: m, description: half wheel base}
  b: {value: 0.17, unit: m, description: half track}
platform:
  mass: m0
  inertia: J0
wheels:
  - {name: fl, position: [a, b],   drive_angle: 0deg, roller_angle: -45deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: fr, position: [a, -b],  drive_angle: 0deg, roller_angle: 45deg,  radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: rl, position: [-a, b],  drive_angle: 0deg, roller_angle: 45deg,  radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: rr, position: [-a, -b], drive_angle: 0deg, roller_angle: -45deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
