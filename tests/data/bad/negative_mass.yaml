# bad: a negative numeric mass
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: -2.5
