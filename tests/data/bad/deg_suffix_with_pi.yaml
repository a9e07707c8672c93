# bad: an angle with pi (radians) marked as degrees
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    theta: pi/4 deg
    mass: 1
