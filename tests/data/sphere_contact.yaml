# The Fig. 8b vehicle (specs/sphere_fig8b.yaml: the same geometry and inertia) with a mass, gravity and a friction
# coefficient on each wheel, for the contact forces, normal loads and utilisation on a sphere (docs/contact.md;
# tests/emit/test_sphere_contact.cpp, tests/cli/sphere.sh). The centre of mass lies on body axis 3 at r0 = 0.05 m,
# on the wheels' side of the centre: with the vertical gamma = (0, 0, -1) the vehicle rests at the bottom of the
# sphere on w1 and w2 (N = 0.625 m g each; w3, on the plane of symmetry x = 0, carries nothing).
name: sphere_contact
surface: {sphere: {radius: R, side: inside, gravity: g}}
parameters:
  R: {value: 0.2, unit: m, description: sphere radius}
  h: {value: 0.1, unit: m, description: wheel radius (2h = R)}
  a: {value: 0.06, unit: m}
  b: {value: 0.05, unit: m}
  J: {value: 1.5e-3, unit: kg m^2, description: wheel axial inertia}
  I11: {value: 0.06, unit: kg m^2}
  I22: {value: 0.05, unit: kg m^2}
  I23: {value: 0.006, unit: kg m^2}
  I33: {value: 0.04, unit: kg m^2}
  m: {value: 2, unit: kg}
  r0: {value: 0.05, unit: m}
  g: {value: 9.81, unit: m/s^2}
  mu12: {value: 0.6, description: roller-sphere friction of w1 and w2}
vehicle:
  mass: m
  inertia: [[I11, 0, 0], [0, I22, I23], [0, I23, I33]]
  com: [0, 0, r0]
wheels:
  - {name: w1, position: [a, 0, sqrt((R - h)^2 - a^2)], axle: [-sqrt((R - h)^2 - a^2), 0, a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J, mu: mu12}
  - {name: w2, position: [-a, 0, sqrt((R - h)^2 - a^2)], axle: [-sqrt((R - h)^2 - a^2), 0, -a], roller_axis: [0, 1, 0], radius: h, inertia_axial: J, mu: mu12}
  - {name: w3, position: [0, b, sqrt((R - h)^2 - b^2)], axle: [0, sqrt((R - h)^2 - b^2), -b], roller_axis: [1, 0, 0], radius: h, inertia_axial: J, mu: 0.8}
