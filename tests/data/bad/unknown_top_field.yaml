# bad: a misspelt top-level field
name: arm
gravty: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
