name: x
surface: plane
parameters:
  m: 1
platform: {mass: "m*sin(\n)", inertia: 1}
wheels: []
