# A test model (written for symdyn's tests, issue "Trust"): a planar 3R arm whose middle link is
# massless with zero inertia. M(q) stays positive definite (link 3 carries mass), so every
# function is generated, forward_dynamics included.
name: massless_middle
convention: modified
gravity: [0, -9.81, 0]
links:
  - name: link1
    joint: revolute
    mass: 2
    com: [0.3, 0, 0]
    inertia: {ixx: 0.01, iyy: 0.02, izz: 0.03}
  - name: link2
    joint: revolute
    a: 0.5
    mass: 0
    inertia: {ixx: 0, iyy: 0, izz: 0}
  - name: link3
    joint: revolute
    a: 0.4
    mass: 1.5
    com: [0.2, 0, 0]
    inertia: {ixx: 0.01, iyy: 0.01, izz: 0.02}
