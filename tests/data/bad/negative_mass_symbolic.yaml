# bad: a decidably negative symbolic mass
name: arm
gravity: [0, 0, -9.81]
parameters:
  m1: symbolic
links:
  - name: link1
    joint: revolute
    mass: -m1
