# Found by the sanitizer suite (-DSYMDYN_SANITIZE=address,undefined): 0^-1 (and 0^0) threw from
# GiNaC's power::eval, which leaks the power object it has just allocated (LeakSanitizer: 40
# bytes). Now the reader refuses it first: exit 2, "division by zero in '0^-1'".
name: arm
gravity: [0, 0, -9.81]
links:
  - name: link1
    joint: revolute
    a: 0^-1
    mass: 1
