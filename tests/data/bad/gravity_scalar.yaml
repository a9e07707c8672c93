# bad: gravity is a scalar
name: arm
gravity: -9.81
links:
  - name: link1
    joint: revolute
    mass: 1
