# A test model (written for symdyn's tests): a PUMA-like shoulder and elbow whose parallel joints
# 2 and 3 (alpha_2 = 0) make the generator use the angle sum c23, with a DH theta offset on joint
# 3 so that the sum is cos(q_2 + q_3 + 0.3), and a wrist joint that is not parallel.
name: offset_elbow
convention: modified
gravity: [0, 0, -9.81]
links:
  - {name: l1, joint: revolute, alpha: 0, a: 0, d: 0.3, mass: 2.0, com: [0, 0.02, -0.1],
     inertia: {ixx: 0.03, iyy: 0.03, izz: 0.02}}
  - {name: l2, joint: revolute, alpha: -pi/2, a: 0.05, d: 0.1, mass: 1.5, com: [0.2, 0.01, 0.02],
     inertia: {ixx: 0.01, iyy: 0.04, izz: 0.04, ixy: 0.002}}
  - {name: l3, joint: revolute, alpha: 0, a: 0.4, d: -0.05, theta: 0.3, mass: 0.9,
     com: [0.15, 0, 0.01], inertia: {ixx: 0.005, iyy: 0.02, izz: 0.02, ixz: -0.001}}
  - {name: l4, joint: revolute, alpha: pi/2, a: 0.02, d: 0.35, mass: 0.4, com: [0, 0, -0.03],
     inertia: {ixx: 0.002, iyy: 0.002, izz: 0.001}}
