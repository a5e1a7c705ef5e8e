name: x
surface: plane
parameters:
  m: 1
platform: {mass: sqrt(), inertia: 1}
wheels: []
