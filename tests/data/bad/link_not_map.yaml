# bad: a link is a scalar
name: arm
gravity: [0, 0, -9.81]
links:
  - link1
