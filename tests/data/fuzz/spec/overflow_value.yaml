name: x
surface: plane
parameters:
  m: 1
platform: {mass: 1e300*1e300, inertia: 1}
wheels: []
