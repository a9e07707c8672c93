# bad: a misspelt link field
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mas: 1
