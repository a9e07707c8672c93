# bad: an expression using an undeclared parameter
name: arm
gravity: [0, 0, -9.81]
parameters:
  m1: symbolic
links:
  - name: link1
    joint: revolute
    mass: m3
