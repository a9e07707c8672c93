# Good: only the required fields; everything else takes its default.
name: minimal
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
