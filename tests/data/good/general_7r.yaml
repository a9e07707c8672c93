# A test model (written for symdyn's tests): a general 7R arm in modified DH with alternating
# twists alpha = +-pi/2, nonzero a and d on every link, centres of mass off every axis and full
# inertia tensors with products of inertia. Its expanded equations are far too large to read, so
# `symdyn inspect` prints them through named intermediates.
name: general_7r
convention: modified
gravity: [0, 0, -9.81]
links:
  - {name: l1, joint: revolute, alpha: 0, a: 0, d: 0.31, mass: 3.2, com: [0.011, -0.021, -0.12],
     inertia: {ixx: 0.041, iyy: 0.038, izz: 0.012, ixy: 0.0011, ixz: -0.0021, iyz: 0.0017}}
  - {name: l2, joint: revolute, alpha: -pi/2, a: 0.05, d: 0.02, mass: 2.9, com: [0.015, 0.14, 0.022],
     inertia: {ixx: 0.032, iyy: 0.011, izz: 0.034, ixy: -0.0013, ixz: 0.0009, iyz: 0.0024}}
  - {name: l3, joint: revolute, alpha: pi/2, a: 0.04, d: 0.39, mass: 2.4, com: [-0.012, 0.018, -0.11],
     inertia: {ixx: 0.027, iyy: 0.025, izz: 0.008, ixy: 0.0008, ixz: 0.0012, iyz: -0.0019}}
  - {name: l4, joint: revolute, alpha: -pi/2, a: 0.06, d: 0.03, mass: 1.9, com: [0.021, 0.09, 0.014],
     inertia: {ixx: 0.018, iyy: 0.006, izz: 0.019, ixy: -0.0007, ixz: 0.0005, iyz: 0.0011}}
  - {name: l5, joint: revolute, alpha: pi/2, a: 0.03, d: 0.32, mass: 1.4, com: [0.008, -0.013, -0.09],
     inertia: {ixx: 0.011, iyy: 0.010, izz: 0.004, ixy: 0.0004, ixz: -0.0006, iyz: 0.0008}}
  - {name: l6, joint: revolute, alpha: -pi/2, a: 0.025, d: 0.015, mass: 0.9, com: [0.012, 0.05, 0.009],
     inertia: {ixx: 0.004, iyy: 0.002, izz: 0.004, ixy: -0.0003, ixz: 0.0002, iyz: 0.0004}}
  - {name: l7, joint: revolute, alpha: pi/2, a: 0.02, d: 0.11, mass: 0.5, com: [0.004, 0.006, 0.03],
     inertia: {ixx: 0.0012, iyy: 0.0011, izz: 0.0008, ixy: 0.0001, ixz: -0.0001, iyz: 0.00015}}
