# A test model (written for symdyn's tests) with DH angles written the ways people write them:
# doubles printed by a numeric toolbox (snapped to the exact multiple of pi/2, with a note),
# degrees with the 'deg' suffix, and a value close to pi/2 that is kept (with a note).
name: dh_angles
convention: modified
gravity: [0, 0, -9.81]
links:
  - {name: l1, joint: revolute, alpha: 0, a: 0, d: 0.3, mass: 2, com: [0, 0, -0.1],
     inertia: {ixx: 0.02, iyy: 0.02, izz: 0.01}}
  - {name: l2, joint: revolute, alpha: 1.5707963267948966, a: 0.05, d: 0, mass: 1.5,
     com: [0.2, 0, 0], inertia: {ixx: 0.005, iyy: 0.03, izz: 0.03}}
  - {name: l3, joint: revolute, alpha: -90deg, a: 0.4, d: 0, theta: 1.5708, mass: 1,
     com: [0.15, 0, 0], inertia: {ixx: 0.003, iyy: 0.01, izz: 0.01}}
