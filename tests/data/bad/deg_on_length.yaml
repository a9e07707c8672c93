# bad: the degree suffix on a length
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    alpha: -90deg
    a: 0.4318deg
    mass: 1
