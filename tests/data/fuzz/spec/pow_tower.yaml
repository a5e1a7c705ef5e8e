name: x
surface: plane
parameters:
  m: 1
platform: {mass: 10^(10^10), inertia: 1}
wheels: []
