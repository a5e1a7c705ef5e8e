name: x
surface: plane
parameters:
  m: 1
platform: {mass: "zeta\t(1e6)", inertia: 1}
wheels: []
