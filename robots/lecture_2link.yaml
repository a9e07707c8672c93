# The two-link arm of the seed lecture notes (Craig-style modified DH):
#   i | alpha_{i-1} | a_{i-1} | d_i | theta_i
#   1 |     0       |   0     |  0  | theta_1     joint 1 vertical
#   2 |    90 deg   |   l1    |  0  | theta_2     joint 2 perpendicular to it, at a1 = l1
#   3 |     0       |   l2    |  0  | 0           tool frame {3}, at a2 = l2 on X2 (fixed)
# Point masses at the link ends: m1 at l1 X1, m2 at l2 X2; gravity along -Z0.
name: lecture_2link
convention: modified
gravity: [0, 0, -g]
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
  - name: link2
    joint: revolute
    alpha: pi/2
    a: l1
    mass: m2
    com: [l2, 0, 0]
  - name: tool
    joint: fixed
    a: l2
    mass: 0
