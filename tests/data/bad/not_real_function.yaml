# bad (issue "Trust"): asin(2) is not real
name: arm
gravity: [0, 0, -9.81]
parameters:
  l1: symbolic
  l2: symbolic
  l3: symbolic
links:
  - name: link1
    joint: revolute
    a: l1*asin(2)
    mass: 1
