# bad: a field given twice
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
    mass: 2
