# A test model (written for symdyn's tests, issue "Trust"): a spatial 3-joint arm whose DH table
# and mass properties use non-polynomial functions of symbolic parameters: a symbolic twist
# (cos(al1), sin(al1) in the rotation), a square root, a cube root, a symbolic power, exp, atan2
# and abs. Each becomes a named temporary computed from the Parameters at the start of a function.
name: parameter_functions
convention: modified
gravity: [0, 0, -g]
parameters:
  al1: symbolic
  l1: symbolic
  l2: symbolic
  k: symbolic
  m: symbolic
  g: symbolic
links:
  - name: link1
    joint: revolute
    mass: m
    com: [0.1, 0.05, l1^(1/3)]
    inertia: {ixx: 0.02, iyy: 0.03, izz: 0.01}
  - name: link2
    joint: revolute
    alpha: al1
    a: sqrt(l1)
    d: 0.1
    mass: m*exp(-l2)
    com: [l2^k, 0.02, 0.01]
    inertia: {ixx: 0.01, iyy: 0.02, izz: 0.015, ixy: 0.001}
  - name: link3
    joint: prismatic
    alpha: atan2(l2, l1)
    a: abs(l1 - l2)
    theta: 0.2
    mass: 2*m
    com: [0.03, -0.02, 0.1]
    inertia: {ixx: 0.005, iyy: 0.006, izz: 0.004}
