# A description holding a carriage return (issue 19): rejected, naming the character.
name: evil
parameters:
  m0: {value: 2.4, unit: kg, description: "mass\rint injected;"}
  J0: 0.03
  mw: 0.2
  Ja: 9.0e-5
  Jd: 5.0e-5
  r: 0.03
  L: 0.15
platform: {mass: m0, inertia: J0}
wheels:
  - {name: w1, position: [L, 0],                  drive_angle: 90deg,  radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: w2, position: [-L/2, L*sqrt(3)/2],     drive_angle: 210deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: w3, position: [-L/2, -L*sqrt(3)/2],    drive_angle: 330deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
