# Six omniwheels at 60deg spacing on a ring of radius L, drive tangent.
name: hex6
surface: plane
parameters:
  m0: {value: 9.0, unit: kg, description: platform mass}
  J0: {value: 0.25, unit: kg m^2, description: platform yaw inertia about its centre of mass}
  mw: {value: 0.3, unit: kg, description: wheel mass}
  Ja: {value: 2.4e-4, unit: kg m^2, description: wheel axial inertia}
  Jd: {value: 1.3e-4, unit: kg m^2, description: wheel diametral inertia}
  r: {value: 0.04, unit: m, description: wheel radius}
  L: {value: 0.25, unit: m, description: distance of the wheel centres from O}
platform:
  mass: m0
  inertia: J0
  com: [0, 0]
wheels:
  - {name: w1, position: [L, 0],                drive_angle: 90deg,  radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: w2, position: [L/2, L*sqrt(3)/2],    drive_angle: 150deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: w3, position: [-L/2, L*sqrt(3)/2],   drive_angle: 210deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: w4, position: [-L, 0],               drive_angle: 270deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: w5, position: [-L/2, -L*sqrt(3)/2],  drive_angle: 330deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: w6, position: [L/2, -L*sqrt(3)/2],   drive_angle: 30deg,  radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
