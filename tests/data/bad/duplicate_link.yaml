# bad: two links with the same name
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
  - name: link1
    joint: revolute
    mass: 1
