# Stanford arm (Scheinman), RRPRRR, standard DH. Kinematics as in Paul, "Robot Manipulators"
# (1981) and the Robotics Toolbox's mdl_stanford: d1 = 0.412, d2 = 0.154, joint 3 prismatic
# with theta3 = -pi/2, d6 = 0.263. The inertial parameters are illustrative (physically valid,
# of the right order); no published torques are reproduced with this model, it is checked
# against KDL and the symbolic identities.
name: stanford_arm
convention: standard
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    d: 0.412
    alpha: -pi/2
    mass: 9.29
    com: [0, 0.0175, -0.1105]
    inertia: {ixx: 0.276, iyy: 0.255, izz: 0.071}
  - name: link2
    joint: revolute
    d: 0.154
    alpha: pi/2
    mass: 5.01
    com: [0, -0.1054, 0]
    inertia: {ixx: 0.108, iyy: 0.018, izz: 0.100}
  - name: boom
    joint: prismatic
    theta: -pi/2
    d: 0
    mass: 4.25
    com: [0, 0, -0.6447]
    inertia: {ixx: 2.51, iyy: 2.51, izz: 0.006}
  - name: link4
    joint: revolute
    alpha: -pi/2
    mass: 1.08
    com: [0, 0.092, -0.054]
    inertia: {ixx: 0.002, iyy: 0.001, izz: 0.001}
  - name: link5
    joint: revolute
    alpha: pi/2
    mass: 0.63
    com: [0, 0.0566, 0.003]
    inertia: {ixx: 0.003, iyy: 0.003, izz: 0.0004}
  - name: link6
    joint: revolute
    d: 0.263
    mass: 0.51
    com: [0, 0, 0.1554]
    inertia: {ixx: 0.013, iyy: 0.013, izz: 0.0003}
