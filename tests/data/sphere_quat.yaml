# The Fig. 8b vehicle (specs/sphere_fig8b.yaml) with the orientation quaternion in the state, for tests.
name: sphere_quat
surface: {sphere: {radius: 0.2, side: inside, gravity: g, orientation: quaternion}}
parameters:
  J: {value: 1.5e-3, unit: kg m^2, description: wheel axial inertia}
  I11: {value: 0.06, unit: kg m^2, description: inertia of the vehicle about the sphere's centre}
  I22: {value: 0.05, unit: kg m^2}
  I23: {value: 0.006, unit: kg m^2}
  I33: {value: 0.04, unit: kg m^2}
  m: {value: 0, unit: kg, description: total mass (enters only with gravity)}
  r0: {value: 0, unit: m, description: centre of mass on the body axis 3}
  g: {value: 0, unit: m/s^2, description: gravity}
vehicle:                      # totals about the sphere's centre, wheels included
  mass: m
  inertia: [[I11, 0, 0], [0, I22, I23], [0, I23, I33]]
  com: [0, 0, r0]
wheels:   # r_i = (+-a, 0, sqrt(Rw^2 - a^2)), (0, b, sqrt(Rw^2 - b^2)); n_i = r_i x alpha_i / Rw; radius h
  - {name: w1, position: [0.06, 0, 0.08], axle: [-0.8, 0, 0.6], roller_axis: [0, 1, 0], radius: 0.1, inertia_axial: J}
  - {name: w2, position: [-0.06, 0, 0.08], axle: [-0.8, 0, -0.6], roller_axis: [0, 1, 0], radius: 0.1, inertia_axial: J}
  - {name: w3, position: [0, 0.05, sqrt(3)/20], axle: [0, sqrt(3)/2, -0.5], roller_axis: [1, 0, 0], radius: 0.1, inertia_axial: J}
