# bad: a motor block without 'gear_ratio'
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
    motor: {inertia: 1e-4}
