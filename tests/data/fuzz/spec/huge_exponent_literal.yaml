name: x
surface: plane
parameters:
  m: 1
platform: {mass: 1e999999999, inertia: 1}
wheels: []
