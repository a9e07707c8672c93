# bad: the top level is a sequence
- name: arm
