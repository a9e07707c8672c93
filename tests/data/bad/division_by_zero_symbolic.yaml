# bad (issue "Trust"): a divisor that is 0 once multiplied out
name: arm
gravity: [0, 0, -9.81]
parameters:
  l1: symbolic
  l2: symbolic
  l3: symbolic
links:
  - name: link1
    joint: revolute
    a: l1/((l2 + 1)^2 - l2^2 - 2*l2 - 1)
    mass: 1
