# The place of the robot_table loop (primitives/worlds/robot_table.yaml): place(a, b) with a in
# the hand, from the posture place_1.yaml starts in (the end of a grasp where the world's a
# stands), b and c where the world has them. For `export-rules --scenarios`, as grasp_a.yaml.
robot:
  file: ../../robots/lwr_sdh.urdf
  start: {a1: 0.002, a2: 0.018, a3: -0.056, a4: 1.946, a5: -0.364, a6: -0.394, a7: 1.714, finger1_proximal_joint: 0.1, finger2_proximal_joint: 0.1, finger3_proximal_joint: 0.1}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: b, shape: box, size: [0.1, 0.1, 0.06], position: [0.65, -0.25, 0.33], rpy: [0, 0, 0], role: target}
  - {name: a, shape: cylinder, size: [0.03, 0.15], role: held, link: grasp_center, position: [0, 0, 0.02], rpy: [-1.5707963, 0, 0]}  # in the hand, along the hand's y axis
  - {name: c, shape: cylinder, size: [0.03, 0.15], position: [0.75, 0.3, 0.375], role: obstacle}
