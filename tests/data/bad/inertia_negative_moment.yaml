# bad: an inertia with a negative principal moment
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
    inertia: {ixx: 1, iyy: 1, izz: 1, ixy: 2}
