# Three omniwheels with an offset centre of mass (Borisov Sec. 3, case 1): the vehicle "omni3_offset_com" of
# tests/data/reference/omni3_free.json, for the free-motion tests (tests/papers/test_borisov_free_motion.cpp).
# Its axles n_i are radial (n_i = r_i / |r_i| for wheels 2 and 3); drive = axle x e_z. Given as r_i here: the
# decimals of the normalised vectors make exact rationals whose huge integers the emitter prints as integer
# literals (reported).
name: omni3_offset_com
surface: plane
platform: {mass: 2.5, inertia: 0.03, com: [0.05, 0.02]}
wheels:
  - {name: w1, position: [0, 0.16], axle: [0, 1], radius: 0.05, mass: 0.4, inertia_axial: 0.0005, inertia_diametral: 0.00026}
  - {name: w2, position: [-0.14, -0.08], axle: [-0.14, -0.08], radius: 0.05, mass: 0.4,
     inertia_axial: 0.0005, inertia_diametral: 0.00026}
  - {name: w3, position: [0.13, -0.075], axle: [0.13, -0.075], radius: 0.04, mass: 0.3,
     inertia_axial: 0.00024, inertia_diametral: 0.000125}
