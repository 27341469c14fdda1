# arm6_gripper placing: the cylinder in the hand (as grasp_cylinder.yaml grasps it), the support
# box in the middle of the table.
robot:
  file: ../../robots/arm6_gripper.urdf
  start: {j2: 0.5, j3: 1.5, j5: -0.45, finger_left: 0.028, finger_right: 0.028}
  home: {j2: -0.1, j3: 1.9, j5: -0.2, finger_left: 0.03, finger_right: 0.03}
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: box1, shape: box, size: [0.1, 0.1, 0.06], position: [0.65, -0.2, 0.33], role: target}
  - {name: cyl0, shape: cylinder, size: [0.03, 0.15], role: held, link: grasp_center, position: [0, 0, 0], rpy: [0, 1.5707963, 0]}  # along the palm's x axis
