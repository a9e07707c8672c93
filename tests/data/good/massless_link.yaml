# A test model (written for symdyn's tests, issue "Trust"): Craig's planar 2R arm (Example 6.6)
# with a massless second link with zero inertia (a frame-only link). Joint 2 moves no mass, so
# M(q) is singular for every q: everything but forward_dynamics is generated, with a note.
name: massless_link
convention: modified
gravity: [0, -g, 0]
parameters:
  m1: symbolic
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
    a: l1
    mass: 0
    com: [l2, 0, 0]
    inertia: {ixx: 0, iyy: 0, izz: 0}
