name: x
surface: plane
parameters:
  m: 1
platform: {mass: exp(exp(exp(100))), inertia: 1}
wheels: []
