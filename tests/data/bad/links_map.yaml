# bad: 'links' is a mapping
name: arm
gravity: [0, 0, -9.81]
links: {}
