# bad: a parameter named like a joint variable
name: arm
gravity: [0, 0, -9.81]
parameters:
  l1: symbolic
  q1: symbolic
links:
  - name: link1
    joint: revolute
    mass: 1
