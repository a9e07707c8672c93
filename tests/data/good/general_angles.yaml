# A test model (written for symdyn's tests): DH angles with no closed-form cosine, written the
# ways people write them: a decimal in radians (0.3), a near-miss of pi/2 that is kept (1.5708,
# with a note), a decimal in degrees (-72.5deg = -29 pi/72), an exact angle with a closed form
# (pi/6: cos = sqrt(3)/2), and a prismatic joint with a constant theta (0.4). Their cos and sin
# become exact points of the unit circle (kinematics.cpp), checked against KDL in
# tests/test_newton_euler.cpp.
name: general_angles
convention: modified
gravity: [0, 0, -9.81]
links:
  - {name: l1, joint: revolute, alpha: 0, a: 0, d: 0.3, mass: 2.1, com: [0.01, -0.02, -0.1],
     inertia: {ixx: 0.021, iyy: 0.019, izz: 0.011, ixy: 0.001}}
  - {name: l2, joint: revolute, alpha: 0.3, a: 0.05, d: 0.02, mass: 1.6, com: [0.2, 0.01, 0.02],
     inertia: {ixx: 0.006, iyy: 0.031, izz: 0.029, ixz: -0.0008}}
  - {name: l3, joint: revolute, alpha: 1.5708, a: 0.4, d: 0, theta: 0.2, mass: 1.1,
     com: [0.15, 0, 0.01], inertia: {ixx: 0.003, iyy: 0.012, izz: 0.011, iyz: 0.0005}}
  - {name: l4, joint: prismatic, alpha: -72.5deg, a: 0.03, d: 0.1, theta: 0.4, mass: 0.7,
     com: [0, 0.01, -0.05], inertia: {ixx: 0.002, iyy: 0.002, izz: 0.0007}}
  - {name: l5, joint: revolute, alpha: pi/6, a: 0.02, d: 0.08, mass: 0.4, com: [0.01, 0.005, 0.02],
     inertia: {ixx: 0.0008, iyy: 0.0007, izz: 0.0005, ixy: 0.0001}}
