# bad: a numeric parameter uses a parameter declared after it
name: arm
gravity: [0, 0, -g]
parameters:
  g: 2*g0
  g0: 4.905
links:
  - name: link1
    joint: revolute
    mass: 1
