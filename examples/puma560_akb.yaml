# A copy of ../robots/puma560_akb.yaml, so that this example project stands alone.
# PUMA 560, modified DH (Craig): Armstrong, Khatib & Burdick, "The Explicit Dynamic Model and
# Inertial Parameters of the PUMA 560 Arm", ICRA 1986, as in the Robotics Toolbox for MATLAB
# (petercorke/robotics-toolbox-matlab @ bd7a9d75, models/mdl_puma560akb.m lines 45-105,
# LGPL-2.1-or-later). Rigid bodies only: the paper's friction is unknown, and the motor
# inertias (Jm = 291e-6, 409e-6, 299e-6, 35e-6, 35e-6, 35e-6 with the gear ratios of
# puma560.yaml) are left out so that this model is the rigid-body benchmark of the README.
name: puma560_akb
convention: modified
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    alpha: 0
    a: 0
    d: 0
    mass: 0
    inertia: {ixx: 0, iyy: 0, izz: 0.35}
  - name: link2
    joint: revolute
    alpha: -pi/2
    a: 0
    d: 0.2435
    mass: 17.4
    com: [0.068, 0.006, -0.016]
    inertia: {ixx: 0.13, iyy: 0.524, izz: 0.539}
  - name: link3
    joint: revolute
    alpha: 0
    a: 0.4318
    d: -0.0934
    mass: 4.8
    com: [0, -0.070, 0.014]
    inertia: {ixx: 0.066, iyy: 0.0125, izz: 0.066}
  - name: link4
    joint: revolute
    alpha: pi/2
    a: -0.0203
    d: 0.4331
    mass: 0.82
    com: [0, 0, -0.019]
    inertia: {ixx: 1.8e-3, iyy: 1.8e-3, izz: 1.3e-3}
  - name: link5
    joint: revolute
    alpha: -pi/2
    a: 0
    d: 0
    mass: 0.34
    inertia: {ixx: 0.3e-3, iyy: 0.3e-3, izz: 0.4e-3}
  - name: link6
    joint: revolute
    alpha: pi/2
    a: 0
    d: 0
    mass: 0.09
    com: [0, 0, 0.032]
    inertia: {ixx: 0.15e-3, iyy: 0.15e-3, izz: 0.04e-3}
