# A test model (written for symdyn's tests, issue "Trust"): Craig's planar 2R arm (Example 6.6)
# whose second link length is l1 cos(sin(l2)), a symbolic angle inside a length. The generator
# computes cos(sin(l2)) once at the start of each function that needs it.
name: angle_in_length
convention: modified
gravity: [0, -g, 0]
parameters:
  m1: symbolic
  m2: symbolic
  l1: symbolic
  l2: symbolic
  g: symbolic
links:
  - name: link1
    joint: revolute
    mass: m1
    com: [l1, 0, 0]
    inertia: {ixx: 0, iyy: 0, izz: 0}
  - name: link2
    joint: revolute
    a: l1*cos(sin(l2))
    mass: m2
    com: [l2, 0, 0]
    inertia: {ixx: 0, iyy: 0, izz: 0}
