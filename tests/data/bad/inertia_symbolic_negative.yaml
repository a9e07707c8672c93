# bad: a decidably negative symbolic moment
name: arm
gravity: [0, 0, -9.81]
parameters:
  I1: symbolic
links:
  - name: link1
    joint: revolute
    mass: 1
    inertia: {ixx: I1, iyy: I1, izz: -I1}
