# arm6_gripper homing: from a grasp in the middle of the table.
robot:
  file: ../../robots/arm6_gripper.urdf
  start: {j2: 0.5, j3: 1.5, j5: -0.45, finger_left: 0.045, finger_right: 0.045}
  home: {j2: -0.1, j3: 1.9, j5: -0.2, finger_left: 0.03, finger_right: 0.03}
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl2, shape: cylinder, size: [0.03, 0.15], position: [0.7, 0.2, 0.375], role: obstacle}
