# bad (issue "Trust"): an exact number with more than 4096 bits
name: arm
gravity: [0, 0, -9.81]
parameters:
  l1: symbolic
  l2: symbolic
  l3: symbolic
links:
  - name: link1
    joint: revolute
    a: (2^64)^64^64
    mass: 1
