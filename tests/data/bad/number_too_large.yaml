# bad (issue "Trust"): a number beyond the range of double
name: arm
gravity: [0, 0, -9.81]
parameters:
  l1: symbolic
  l2: symbolic
  l3: symbolic
links:
  - name: link1
    joint: revolute
    a: 10^400*l1
    mass: 1
