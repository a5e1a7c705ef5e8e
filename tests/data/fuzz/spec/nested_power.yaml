name: x
surface: plane
parameters:
  m: 1
platform: {mass: ((2^64)^64)^64, inertia: 1}
wheels: []
