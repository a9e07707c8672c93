# bad: gravity has two entries
name: arm
gravity: [0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
