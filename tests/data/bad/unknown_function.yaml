# bad (issue "Trust"): a function the generated C++ cannot call
name: arm
gravity: [0, 0, -9.81]
parameters:
  l1: symbolic
  l2: symbolic
  l3: symbolic
links:
  - name: link1
    joint: revolute
    a: gamma(l1)
    mass: 1
