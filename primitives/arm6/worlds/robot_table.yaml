# The world of domains/robot_table for `nidplan run` with arm6_gripper (docs/robots.md): the arm
# at home beside the table, the cylinders a and c and the box b on it, as
# primitives/worlds/robot_table.yaml places them for the lwr_sdh.
robot:
  file: ../../robots/arm6_gripper.urdf
  start: {j2: -0.1, j3: 1.9, j5: -0.2, finger_left: 0.03, finger_right: 0.03}
  home: {j2: -0.1, j3: 1.9, j5: -0.2, finger_left: 0.03, finger_right: 0.03}
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: a, shape: cylinder, size: [0.03, 0.15], position: [0.65, 0, 0.375], role: target}
  - {name: b, shape: box, size: [0.1, 0.1, 0.06], position: [0.65, -0.25, 0.33], role: target}
  - {name: c, shape: cylinder, size: [0.03, 0.15], position: [0.75, 0.3, 0.375], role: obstacle}
