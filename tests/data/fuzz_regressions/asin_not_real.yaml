# Found by fuzz_pipeline (scripts/fuzz.sh): a parameter function whose value is not real
# (asin(2) is complex) got past the loader and ended in "internal error: power::eval(): division
# by zero" in generation. Now: exit 2 at the field.
name: arm
gravity: [0, 0, -9.81]
parameters:
  l1: symbolic
  l2: symbolic
  l3: symbolic
links:
  - name: link1
    joint: revolute
    a: l1*asin(2)
    mass: 1
