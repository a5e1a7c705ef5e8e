# The Fig. 8b vehicle (specs/sphere_fig8b.yaml, the same parameters in the same order) with the orientation
# quaternion in the state, for tests.
name: sphere_quat
surface: {sphere: {radius: R, side: inside, gravity: g, orientation: quaternion}}
parameters:
  R: {value: 0.2, unit: m, description: sphere radius}
  h: {value: 0.1, unit: m, description: wheel radius (2h = R)}
  a: {value: 0.06, unit: m, description: offset of wheels w1 and w2 along body axis 1}
  b: {value: 0.05, unit: m, description: offset of wheel w3 along body axis 2}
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
wheels:   # r_i = (+-a, 0, sqrt((R - h)^2 - a^2)), (0, b, sqrt((R - h)^2 - b^2)); axles tangent (normalised by the reader)
  - {name: w1, position: [a, 0, sqrt((R - h)^2 - a^2)], axle: [-sqrt((R - h)^2 - a^2), 0, a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J}
  - {name: w2, position: [-a, 0, sqrt((R - h)^2 - a^2)], axle: [-sqrt((R - h)^2 - a^2), 0, -a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J}
  - {name: w3, position: [0, b, sqrt((R - h)^2 - b^2)], axle: [0, sqrt((R - h)^2 - b^2), -b], roller_axis: [1, 0, 0], radius: h, inertia_axial: J}
