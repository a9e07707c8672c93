# distal end of each link. Modified DH (Craig). Gravity acts along -Y0.
# bad (issue "Trust"): a division by zero (was reported as "cannot parse").
name: craig_2r
convention: modified
gravity: [0, -g, 0]
parameters:
  m1: symbolic
  m2: symbolic
  l1: symbolic
  l2: symbolic
  g: symbolic
links:
  - name: link1
    joint: revolute
    alpha: 0
    a: 0
    d: 0
    theta: 0
    mass: m1
    com: [l1, 0, 0]
    inertia: {ixx: 0, iyy: 0, izz: 0}
  - name: link2
    joint: revolute
    alpha: 0
    a: 1/0
    d: 0
    theta: 0
    mass: m2
    com: [l2, 0, 0]
    inertia: {ixx: 0, iyy: 0, izz: 0}
