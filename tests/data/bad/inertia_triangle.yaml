# bad: an inertia violating the triangle inequality
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
    inertia:
      ixx: 1
      iyy: 1
      izz: 3
