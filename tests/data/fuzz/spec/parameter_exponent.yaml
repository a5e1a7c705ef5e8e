name: x
surface: plane
parameters:
  m: 1
platform: {mass: 2^m, inertia: 1}
wheels: []
