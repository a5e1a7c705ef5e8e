# Zeidis & Zimmermann (2019): four Mecanum wheels, parameters of their Eq. (101).
# Body origin O = centre of mass C; wheel numbering 1..4 = fl, fr, rl, rr (their Eq. 10), which reproduces Eq. (11).
name: zeidis2019
surface: plane
parameters:
  m0: {value: 3.1, unit: kg, description: platform mass}
  J0: {value: 0.032, unit: kg m^2, description: platform yaw inertia about its centre of mass}
  m1: {value: 0.35, unit: kg, description: wheel mass}
  J1: {value: 6.25e-4, unit: kg m^2, description: wheel axial inertia}
  J2: {value: 3.13e-4, unit: kg m^2, description: wheel diametral inertia}
  R: {value: 0.05, unit: m, description: wheel radius}
  rho: {value: 0.15, unit: m, description: half wheel base (longitudinal)}
  l: {value: 0.15, unit: m, description: half track (lateral)}
platform:
  mass: m0
  inertia: J0
  com: [0, 0]
wheels:
  - {name: fl, position: [rho, l],   drive_angle: 0deg, roller_angle: -45deg, radius: R, mass: m1, inertia_axial: J1, inertia_diametral: J2}
  - {name: fr, position: [rho, -l],  drive_angle: 0deg, roller_angle: 45deg,  radius: R, mass: m1, inertia_axial: J1, inertia_diametral: J2}
  - {name: rl, position: [-rho, l],  drive_angle: 0deg, roller_angle: 45deg,  radius: R, mass: m1, inertia_axial: J1, inertia_diametral: J2}
  - {name: rr, position: [-rho, -l], drive_angle: 0deg, roller_angle: -45deg, radius: R, mass: m1, inertia_axial: J1, inertia_diametral: J2}
