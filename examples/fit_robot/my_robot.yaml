# A robot of our own, not bundled with omnigen: four Mecanum wheels on a 0.32 m x 0.26 m rectangle.
name: my_robot
parameters:
  m0: {value: 4.5, unit: kg, description: platform mass}
  J0: {value: 0.06, unit: kg m^2, description: platform yaw inertia about its centre of mass}
  mw: {value: 0.25, unit: kg, description: wheel mass}
  Ja: {value: 1.2e-4, unit: kg m^2, description: wheel axial inertia}
  Jd: {value: 7.0e-5, unit: kg m^2, description: wheel diametral inertia}
  r: {value: 0.04, unit: m, description: wheel radius}
  a: {value: 0.16, unit: m, description: half the wheelbase}
  b: {value: 0.13, unit: m, description: half the track}
platform: {mass: m0, inertia: J0}
wheels:
  - {name: fl, position: [a, b], drive_angle: 0deg, roller_angle: -45deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: fr, position: [a, -b], drive_angle: 0deg, roller_angle: 45deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: rl, position: [-a, b], drive_angle: 0deg, roller_angle: 45deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: rr, position: [-a, -b], drive_angle: 0deg, roller_angle: -45deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
