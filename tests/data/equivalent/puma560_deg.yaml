# robots/puma560.yaml with its DH angles in degrees, for tests/test_yaml_loader.cpp: `angles:
# degrees` reads every alpha and theta in degrees (90 -> pi/2 exactly), and a value may also say
# so itself (`-90deg`, allowed together with `angles: degrees`). It must load to the same DH
# expressions as the original, and so to the same model. Everything else is copied unchanged.
# Parameters: Corke & Armstrong-Helouvry 1994, with their source, as in robots/puma560.yaml.
name: puma560_deg
convention: standard
angles: degrees
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    d: 0.67183
    a: 0
    alpha: 90
    mass: 0
    com: [0, 0, 0]
    inertia: {ixx: 0, iyy: 0.35, izz: 0}
    motor: {inertia: 200e-6, gear_ratio: -62.6111, viscous: 1.48e-3, coulomb: [0.395, -0.435]}
  - name: link2
    joint: revolute
    d: 0
    a: 0.4318
    alpha: 0
    mass: 17.4
    com: [-0.3638, 0.006, 0.2275]
    inertia: {ixx: 0.13, iyy: 0.524, izz: 0.539}
    motor: {inertia: 200e-6, gear_ratio: 107.815, viscous: 0.817e-3, coulomb: [0.126, -0.071]}
  - name: link3
    joint: revolute
    d: 0.15005
    theta: 0deg
    a: 0.0203
    alpha: -90deg
    mass: 4.8
    com: [-0.0203, -0.0141, 0.070]
    inertia: {ixx: 0.066, iyy: 0.086, izz: 0.0125}
    allow_nonphysical_inertia: true  # the consensus values violate Iyy <= Ixx + Izz
    motor: {inertia: 200e-6, gear_ratio: -53.7063, viscous: 1.38e-3, coulomb: [0.132, -0.105]}
  - name: link4
    joint: revolute
    d: 0.4318
    a: 0
    alpha: 90
    mass: 0.82
    com: [0, 0.019, 0]
    inertia: {ixx: 1.8e-3, iyy: 1.3e-3, izz: 1.8e-3}
    motor: {inertia: 33e-6, gear_ratio: 76.0364, viscous: 71.2e-6, coulomb: [11.2e-3, -16.9e-3]}
  - name: link5
    joint: revolute
    d: 0
    a: 0
    alpha: -90
    mass: 0.34
    com: [0, 0, 0]
    inertia: {ixx: 0.3e-3, iyy: 0.4e-3, izz: 0.3e-3}
    motor: {inertia: 33e-6, gear_ratio: 71.923, viscous: 82.6e-6, coulomb: [9.26e-3, -14.5e-3]}
  - name: link6
    joint: revolute
    d: 0
    a: 0
    alpha: 0
    mass: 0.09
    com: [0, 0, 0.032]
    inertia: {ixx: 0.15e-3, iyy: 0.15e-3, izz: 0.04e-3}
    motor: {inertia: 33e-6, gear_ratio: 76.686, viscous: 36.7e-6, coulomb: [3.96e-3, -10.5e-3]}
