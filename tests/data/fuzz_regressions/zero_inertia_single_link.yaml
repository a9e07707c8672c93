# Found by fuzz_pipeline (seed tests/data/good/minimal.yaml): one revolute joint whose link has
# no inertia about the joint axis (a point mass on the axis), so M(q) = 0. Forward dynamics
# divided by the zero pivot: "internal error: power::eval(): division by zero". Now it
# generates, without forward_dynamics, and says why in a note.
name: minimal
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    mass: 1
