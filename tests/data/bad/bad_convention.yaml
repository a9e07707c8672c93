# bad: an unknown DH convention
name: arm
convention: craig
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
