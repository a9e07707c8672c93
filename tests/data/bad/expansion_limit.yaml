# bad (issue "Trust"): a power of a sum that multiplies out to more than 1000 terms
name: arm
gravity: [0, 0, -9.81]
parameters:
  l1: symbolic
  l2: symbolic
  l3: symbolic
links:
  - name: link1
    joint: revolute
    a: (l1 + l2 + l3 + 1)^20
    mass: 1
