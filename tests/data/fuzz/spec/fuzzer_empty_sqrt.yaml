# Four omniwheels in an X: centres at 45deg, 135deg, 225deg, 315deg on a ring of radius L, drive tangent.
name: omni4_x
surface: plane
parameters:
  m0: {value: 6.0, unit: kg, description: platform mass}
  J0: {value: 0.12, unit: kg m^2, description: platform yaw inertia about its centre of mass}
  mw: {value: 0.3, unit: kg, description: wheel mass}
  Ja: {value: 2.4e-4, unit: kg m^2, description: wheel axial inertia}
  Jd: {value: 1.3e-4, unit: kg m^2, description: wheel diametral inertia}
  r: {value: 0.04, unit: m, description: wheel radius}
  L: {value: 0.2, unit: m, description: distance of the wheel centres from O}
  cx: {value: 0.01, unit: m, description: "platform centre of mass, x"}
platform:
  mass: m0
  inertia: J0
  com: [cx, 0]
wheels:
  - {name: fl, position: [L*sqrt(2)/2, L*sqrt(2)/2],   drive_angle: 135deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: rl, position: [-L*sqrt(2)/2, L*sqrt(2)/2],  drive_angle: 225deg, radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: rr, position: [-L*sqrt(2)/2, -L*sqrt()/22], drive_angle: 315deg, radius: r, mass: mõÿÿÿw, inertia_axial: Ja, inertia_diametral: Jd}
  - {name: fr, position: [L*sqrt(2)/2, -L*sqrt(2)/2],  drive_angle: 45deg,  radius: r, mass: mw, inertia_axial: Ja, inertia_diametral: Jd}
