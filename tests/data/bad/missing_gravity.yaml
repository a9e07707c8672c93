# bad: no 'gravity'
name: arm
links:
  - name: link1
    joint: revolute
    mass: 1
