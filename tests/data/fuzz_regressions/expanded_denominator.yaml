# Found by fuzz_pipeline: a length whose denominator only simplifies after expansion
# ((l2 + 1)^2 - l2^2 - 1 = 2 l2), on a link with no inertia about its axis (singular M(q)).
# It crashed with "internal error: power::eval(): division by zero". Now it generates.
name: arm
gravity: [0, 0, -9.81]
parameters:
  l1: symbolic
  l2: symbolic
  l3: symbolic
links:
  - name: link1
    joint: revolute
    a: l1/((l2 + 1)^2 - l2^2 - 0*l2 - 1)
    mass: 1
