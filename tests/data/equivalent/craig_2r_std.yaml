# Craig's planar 2R arm (robots/craig_2r.yaml, modified DH) re-described BY HAND in standard DH,
# for tests/test_identities.cpp: both files describe the same arm, so they must give the same
# torques. Standard row i: a_i = l_i, alpha_i = 0, so the standard frame {i} sits at the distal end
# of link i, which is exactly where Craig's point mass m_i is: com = [0, 0, 0] in {i}.
# (Modified: frame {i} at joint i, m_i at (l_i, 0, 0) in {i}; com_mdh = (a_i, 0, 0) + com_std.)
name: craig_2r_std
convention: standard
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
    a: l1
    d: 0
    theta: 0
    mass: m1
    com: [0, 0, 0]
    inertia: {ixx: 0, iyy: 0, izz: 0}
  - name: link2
    joint: revolute
    alpha: 0
    a: l2
    d: 0
    theta: 0
    mass: m2
    com: [0, 0, 0]
    inertia: {ixx: 0, iyy: 0, izz: 0}
