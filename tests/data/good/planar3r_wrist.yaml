# A test model (written for symdyn's tests): a planar 3R arm (joints 1-2-3 parallel, so the
# generator uses the angle sums c12 and c123) with a DH theta offset on joint 3, followed by a
# joint that is not parallel. Gravity in the plane.
name: planar3r_wrist
convention: modified
gravity: [0, -9.81, 0]
links:
  - {name: l1, joint: revolute, alpha: 0, a: 0, d: 0, mass: 1.1, com: [0.2, 0.01, 0],
     inertia: {ixx: 0.01, iyy: 0.02, izz: 0.03, ixy: 0.001}}
  - {name: l2, joint: revolute, alpha: 0, a: 0.4, d: 0, mass: 0.9, com: [0.15, 0, 0.02],
     inertia: {ixx: 0.01, iyy: 0.015, izz: 0.02, iyz: -0.002}}
  - {name: l3, joint: revolute, alpha: 0, a: 0.3, d: 0.05, theta: 0.3, mass: 0.5,
     com: [0.1, 0.02, 0], inertia: {ixx: 0.004, iyy: 0.005, izz: 0.006}}
  - {name: l4, joint: revolute, alpha: pi/2, a: 0.2, d: 0, mass: 0.3, com: [0, 0, 0.05],
     inertia: {ixx: 0.002, iyy: 0.002, izz: 0.001}}
