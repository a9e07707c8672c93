# bad: an expression that does not parse
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    alpha: pi/*2
    mass: 1
