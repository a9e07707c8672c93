# bad: an unknown joint type
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: rotary
    mass: 1
