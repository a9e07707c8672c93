# bad: 'name' is not a C++ identifier
name: 2r-arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
