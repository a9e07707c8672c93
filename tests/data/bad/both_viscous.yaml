# bad: viscous friction given on the link side and the motor side
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
    viscous: 0.1
    motor:
      gear_ratio: 10
      viscous: 0.001
