# robots/puma560.yaml (standard DH, Corke & Armstrong-Helouvry consensus parameters) re-described
# BY HAND in modified DH (Craig), for tests/test_identities.cpp: both files describe the same arm,
# so they must give the same joint torques.
#
# Conversion, row i (std row i has d_i, a_i, alpha_i, theta_i and COM/inertia in std frame {i}):
#   * alpha_{i-1}, a_{i-1}: the previous standard row's alpha, a (0, 0 for row 1); d_i, theta_i kept.
#     The MDH frame {i}' is the standard joint frame J_i = {i-1} Rz(theta_i) Dz(d_i), and the
#     standard link frame is {i} = {i}' Dx(a_i) Rx(alpha_i).
#   * COM:     com_mdh = (a_i, 0, 0) + Rx(alpha_i) com_std
#   * inertia: I_mdh = Rx(alpha_i) I_std Rx(alpha_i)^T; all products are 0 and alpha_i is 0 or
#     +-pi/2, so this is diag(ixx, iyy, izz) -> diag(ixx, izz, iyy) when alpha_i = +-pi/2.
#     Rx(+pi/2) maps (x, y, z) -> (x, -z, y);  Rx(-pi/2) maps (x, y, z) -> (x, z, -y).
#   * std alpha_6 = a_6 = 0, so no tool row is needed.
#   row 1: std d 0.67183 a 0 alpha  pi/2; com 0;                                I (0, 0.35, 0) -> (0, 0, 0.35)
#   row 2: std d 0 a 0.4318 alpha 0;       com (0.4318,0,0)+(-0.3638,0.006,0.2275) = (0.068, 0.006, 0.2275)
#   row 3: std d 0.15005 a 0.0203 alpha -pi/2; com (0.0203,0,0)+(-0.0203, 0.070, 0.0141) = (0, 0.070, 0.0141);
#          I (0.066, 0.086, 0.0125) -> (0.066, 0.0125, 0.086)
#   row 4: std d 0.4318 a 0 alpha pi/2;    com Rx(pi/2) (0, 0.019, 0) = (0, 0, 0.019);
#          I (1.8e-3, 1.3e-3, 1.8e-3) -> (1.8e-3, 1.8e-3, 1.3e-3)
#   row 5: std alpha -pi/2;                com 0; I (0.3e-3, 0.4e-3, 0.3e-3) -> (0.3e-3, 0.3e-3, 0.4e-3)
#   row 6: std alpha 0;                    com (0, 0, 0.032); I unchanged
# (Checked independently of symdyn with a small script comparing base-frame COM positions and
# inertias of both descriptions at random joint angles.) Motor blocks are per joint and unchanged.
name: puma560_mdh
convention: modified
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    alpha: 0
    a: 0
    d: 0.67183
    mass: 0
    com: [0, 0, 0]
    inertia: {ixx: 0, iyy: 0, izz: 0.35}
    motor: {inertia: 200e-6, gear_ratio: -62.6111, viscous: 1.48e-3, coulomb: [0.395, -0.435]}
  - name: link2
    joint: revolute
    alpha: pi/2
    a: 0
    d: 0
    mass: 17.4
    com: [0.068, 0.006, 0.2275]
    inertia: {ixx: 0.13, iyy: 0.524, izz: 0.539}
    motor: {inertia: 200e-6, gear_ratio: 107.815, viscous: 0.817e-3, coulomb: [0.126, -0.071]}
  - name: link3
    joint: revolute
    alpha: 0
    a: 0.4318
    d: 0.15005
    mass: 4.8
    com: [0, 0.070, 0.0141]
    inertia: {ixx: 0.066, iyy: 0.0125, izz: 0.086}
    allow_nonphysical_inertia: true  # as in puma560.yaml: the consensus values violate the triangle inequality
    motor: {inertia: 200e-6, gear_ratio: -53.7063, viscous: 1.38e-3, coulomb: [0.132, -0.105]}
  - name: link4
    joint: revolute
    alpha: -pi/2
    a: 0.0203
    d: 0.4318
    mass: 0.82
    com: [0, 0, 0.019]
    inertia: {ixx: 1.8e-3, iyy: 1.8e-3, izz: 1.3e-3}
    motor: {inertia: 33e-6, gear_ratio: 76.0364, viscous: 71.2e-6, coulomb: [11.2e-3, -16.9e-3]}
  - name: link5
    joint: revolute
    alpha: pi/2
    a: 0
    d: 0
    mass: 0.34
    com: [0, 0, 0]
    inertia: {ixx: 0.3e-3, iyy: 0.3e-3, izz: 0.4e-3}
    motor: {inertia: 33e-6, gear_ratio: 71.923, viscous: 82.6e-6, coulomb: [9.26e-3, -14.5e-3]}
  - name: link6
    joint: revolute
    alpha: -pi/2
    a: 0
    d: 0
    mass: 0.09
    com: [0, 0, 0.032]
    inertia: {ixx: 0.15e-3, iyy: 0.15e-3, izz: 0.04e-3}
    motor: {inertia: 33e-6, gear_ratio: 76.686, viscous: 36.7e-6, coulomb: [3.96e-3, -10.5e-3]}
