# bad: an unknown link field with no close match
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
    colour: red
