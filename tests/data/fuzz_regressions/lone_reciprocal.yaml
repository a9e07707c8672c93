# Found by fuzz_pipeline (session 14, a mutation of tests/data/good/parameter_functions.yaml;
# reduced by hand): `inspect` crashed with a stack overflow. A quantity that is a lone power with
# a negative exponent, here M11 = 0.01 + 1/(l1 + l2)^2 from the centre of mass 1/(l1 + l2), sent
# the equation printer's print() and term() to each other without end. Now it prints
# "1/(l₁ + l₂)²".
name: lone_reciprocal
parameters: {l1: symbolic, l2: symbolic}
gravity: [0, 0, -9.81]
links:
  - {name: link1, joint: revolute, alpha: 0, a: 0, d: 0, mass: 1, com: [1/(l1 + l2), 0, 0],
     inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}}
  - {name: link2, joint: prismatic, alpha: "atan2(l2, l1)", a: 0.1, theta: 0.2, mass: 2,
     com: [0.03, -0.02, 0.1], inertia: {ixx: 0.005, iyy: 0.006, izz: 0.004}}
