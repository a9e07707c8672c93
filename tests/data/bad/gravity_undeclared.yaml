# bad: gravity uses an undeclared parameter
name: arm
gravity: [0, 0, -g]
links:
  - name: link1
    joint: revolute
    mass: 1
