# Good: every kind of field (tests/test_yaml_loader.cpp checks the line numbers).
name: two_link
convention: standard
gravity: [0, 0, -g]
parameters:
  l1: symbolic
  m1: symbolic
  g: 9.81
  l2: 0.4318
  Jm: 2e-4
links:
  - name: link1
    joint: revolute
    alpha: pi/2
    a: l1
    d: 0.4318
    mass: m1
    com: [-l1/2, 0, "sqrt(2)/2"]
    inertia: {ixx: 0.1, iyy: 0.2, izz: 0.25, ixy: 0.01}
    armature: 0.5
    viscous: 1.5
    coulomb: [0.2, -0.3]
  - name: link2
    joint: prismatic
    theta: -pi/2
    mass: 2
    inertia: {ixx: m1*l1^2, iyy: m1*l1^2, izz: 0}
    motor:
      inertia: Jm
      gear_ratio: -50
      viscous: 1e-3
      coulomb: [0.01, -0.02]
  - name: tool
    joint: fixed
    a: l2
    mass: 0
