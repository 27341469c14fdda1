# arm6_gripper homing: from the hand turned aside over the table's left.
robot:
  file: ../../robots/arm6_gripper.urdf
  start: {j1: 0.4, j2: 0.3, j3: 1.6, j5: -0.3, finger_left: 0.02, finger_right: 0.02}
  home: {j2: -0.1, j3: 1.9, j5: -0.2, finger_left: 0.03, finger_right: 0.03}
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [0.65, 0, 0.375], role: obstacle}
