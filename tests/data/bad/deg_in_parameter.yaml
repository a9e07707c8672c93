# bad: the degree suffix in a parameter's value (only alpha and theta take it)
name: arm
gravity: [0, 0, -9.81]
parameters:
  twist: -90deg
links:
  - name: link1
    joint: revolute
    alpha: twist
    mass: 1
