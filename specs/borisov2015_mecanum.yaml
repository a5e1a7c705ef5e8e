# Borisov, Kilin, Mamaev (2015), Sec. 4.2: the four-wheel Mecanum vehicle of Examples 1 and 2, in SI.
# The paper gives only the totals m = 3581 g and I = 78346.51 g cm^2 (about O, r_c = 0), so they sit on the
# platform and the wheels are massless with zero diametral inertia. Wheels w1..w4 at (a, b), (-a, b), (-a, -b),
# (a, -b), drive_angle 90deg, rollers +-45deg: this gives the paper's alpha_i up to sign and s_i = 1/sqrt(2).
# (docs/findings.md section 3, item 8: these data are physically inconsistent - a wheel with this axial inertia must weigh at least
# 63 g - but they are the paper's numbers, and only m, I and I_i enter Eq. 2.3.)
# z_c and mu_w are not in the paper: a chosen CoM height and roller-floor friction for the contact check
# (docs/contact.md); they enter only normal_loads and friction_coefficients, never the equations of motion.
name: borisov2015_mecanum
surface: plane
parameters:
  m: {value: 3.581, unit: kg, description: total mass}
  I_O: {value: 0.007834651, unit: kg m^2, description: total yaw inertia about O}
  Iw: {value: 1.19607e-4, unit: kg m^2, description: wheel axial inertia I_i}
  h: {value: 0.0435, unit: m, description: wheel radius}
  a: {value: 0.2444, unit: m, description: half wheel base}
  b: {value: 0.1522, unit: m, description: half track}
  z_c: {value: 0.06, unit: m, description: height of the centre of mass above the ground (chosen)}
  mu_w: {value: 0.5, unit: 1, description: roller-floor friction coefficient (chosen)}
platform:
  mass: m
  inertia: I_O
  com: [0, 0]
  com_height: z_c
wheels:
  - {name: w1, position: [a, b],   drive_angle: 90deg, roller_angle: 45deg,  radius: h, inertia_axial: Iw, mu: mu_w}
  - {name: w2, position: [-a, b],  drive_angle: 90deg, roller_angle: -45deg, radius: h, inertia_axial: Iw, mu: mu_w}
  - {name: w3, position: [-a, -b], drive_angle: 90deg, roller_angle: 45deg,  radius: h, inertia_axial: Iw, mu: mu_w}
  - {name: w4, position: [a, -b],  drive_angle: 90deg, roller_angle: -45deg, radius: h, inertia_axial: Iw, mu: mu_w}
