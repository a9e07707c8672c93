# bad: 'name' is a C++ keyword
name: class
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
