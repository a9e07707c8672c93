# bad: a parameter value that does not parse
name: arm
gravity: [0, 0, -g]
parameters:
  g: 9.81 m/s^2
links:
  - name: link1
    joint: revolute
    mass: 1
