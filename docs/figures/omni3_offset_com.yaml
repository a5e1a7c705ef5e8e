# Borisov, Kilin, Mamaev 2015, Sec. 3: a three-wheel omni vehicle whose centre of mass is off the wheels' centre
# (the reference case of ../shared/reference/data/omni3_free.json). Used by scripts/figures through its path.
name: omni3_offset_com
surface: plane
parameters:
  m0: {value: 2.5, unit: kg, description: platform mass}
  J0: {value: 0.03, unit: kg m^2, description: platform yaw inertia about its centre of mass}
platform:
  mass: m0
  inertia: J0
  com: [0.05, 0.02]
wheels:
  - {name: w1, position: [0, 0.16], drive_angle: 0deg, radius: 0.05, mass: 0.4, inertia_axial: 0.0005, inertia_diametral: 0.00026}
  - {name: w2, position: [-0.14, -0.08], drive_angle: 119.74488deg, radius: 0.05, mass: 0.4, inertia_axial: 0.0005, inertia_diametral: 0.00026}
  - {name: w3, position: [0.13, -0.075], drive_angle: -119.98164deg, radius: 0.04, mass: 0.3, inertia_axial: 0.00024, inertia_diametral: 0.000125}
