# bad: YAML syntax (a key indented inside a plain scalar)
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
     mass: 1
