# A test model (written for symdyn's tests, issue "Trust"): Craig's planar 2R arm (Example 6.6)
# whose second link length is sqrt(l1 - l2), real only for l1 >= l2. Generation must verify it
# at parameter values where it is real, not report a bug.
name: sqrt_difference
convention: modified
gravity: [0, -g, 0]
parameters:
  l1: symbolic
  l2: symbolic
  m1: symbolic
  m2: symbolic
  g: symbolic
links:
  - name: link1
    joint: revolute
    mass: m1
    com: [l1, 0, 0]
    inertia: {ixx: 0, iyy: 0, izz: 0}
  - name: link2
    joint: revolute
    a: sqrt(l1 - l2)
    mass: m2
    com: [l2, 0, 0]
    inertia: {ixx: 0, iyy: 0, izz: 0}
