# bad: an unknown angle unit
name: arm
angles: degree
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    alpha: -90
    mass: 1
