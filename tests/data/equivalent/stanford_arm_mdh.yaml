# robots/stanford_arm.yaml (standard DH) re-described BY HAND in modified DH (Craig), for
# tests/test_identities.cpp: both files describe the same arm, so they must give the same torques.
#
# Conversion, row i: alpha_{i-1}, a_{i-1} = previous standard row's alpha, a; d_i, theta_i kept
# (joint 3 stays prismatic with theta_3 = -pi/2, d_3 = 0 + q3);
#   com_mdh = (a_i, 0, 0) + Rx(alpha_i) com_std      (all a_i are 0 here)
#   I_mdh   = Rx(alpha_i) I_std Rx(alpha_i)^T        (diagonal; iyy <-> izz when alpha_i = +-pi/2)
#   Rx(+pi/2): (x, y, z) -> (x, -z, y);  Rx(-pi/2): (x, y, z) -> (x, z, -y).
#   row 1: std alpha -pi/2: com (0, 0.0175, -0.1105) -> (0, -0.1105, -0.0175); I (0.276, 0.255, 0.071) -> (0.276, 0.071, 0.255)
#   row 2: std alpha  pi/2: com (0, -0.1054, 0)      -> (0, 0, -0.1054);       I (0.108, 0.018, 0.100) -> (0.108, 0.100, 0.018)
#   row 3: std alpha 0:     unchanged
#   row 4: std alpha -pi/2: com (0, 0.092, -0.054)   -> (0, -0.054, -0.092);   I (0.002, 0.001, 0.001) unchanged
#   row 5: std alpha  pi/2: com (0, 0.0566, 0.003)   -> (0, -0.003, 0.0566);   I (0.003, 0.003, 0.0004) -> (0.003, 0.0004, 0.003)
#   row 6: std alpha 0:     unchanged; std alpha_6 = a_6 = 0, so no tool row.
# (Checked independently of symdyn with a small script comparing base-frame COM positions and
# inertias of both descriptions at random joint positions.)
name: stanford_arm_mdh
convention: modified
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    alpha: 0
    a: 0
    d: 0.412
    mass: 9.29
    com: [0, -0.1105, -0.0175]
    inertia: {ixx: 0.276, iyy: 0.071, izz: 0.255}
  - name: link2
    joint: revolute
    alpha: -pi/2
    a: 0
    d: 0.154
    mass: 5.01
    com: [0, 0, -0.1054]
    inertia: {ixx: 0.108, iyy: 0.100, izz: 0.018}
  - name: boom
    joint: prismatic
    alpha: pi/2
    a: 0
    theta: -pi/2
    d: 0
    mass: 4.25
    com: [0, 0, -0.6447]
    inertia: {ixx: 2.51, iyy: 2.51, izz: 0.006}
  - name: link4
    joint: revolute
    alpha: 0
    a: 0
    d: 0
    mass: 1.08
    com: [0, -0.054, -0.092]
    inertia: {ixx: 0.002, iyy: 0.001, izz: 0.001}
  - name: link5
    joint: revolute
    alpha: -pi/2
    a: 0
    d: 0
    mass: 0.63
    com: [0, -0.003, 0.0566]
    inertia: {ixx: 0.003, iyy: 0.0004, izz: 0.003}
  - name: link6
    joint: revolute
    alpha: pi/2
    a: 0
    d: 0.263
    mass: 0.51
    com: [0, 0, 0.1554]
    inertia: {ixx: 0.013, iyy: 0.013, izz: 0.0003}
