# bad: an angle with pi (radians) in a model whose angles are in degrees
name: arm
angles: degrees
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    alpha: 90
    mass: 1
  - name: link2
    joint: revolute
    alpha: -pi/2
    mass: 1
