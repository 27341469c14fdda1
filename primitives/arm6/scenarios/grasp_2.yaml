# arm6_gripper grasping: the target to the right, nearer the robot.
robot:
  file: ../../robots/arm6_gripper.urdf
  start: {j2: -0.1, j3: 1.9, j5: -0.2, finger_left: 0.03, finger_right: 0.03}
  home: {j2: -0.1, j3: 1.9, j5: -0.2, finger_left: 0.03, finger_right: 0.03}
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [0.55, -0.15, 0.375], role: target}
  - {name: cyl2, shape: cylinder, size: [0.03, 0.15], position: [0.8, 0.1, 0.375], role: obstacle}
