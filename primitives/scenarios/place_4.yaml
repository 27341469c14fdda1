# Placing: the support box among three cylinders.
robot:
  file: ../robots/lwr_sdh.urdf
  start: {a1: -0.183, a2: -0.136, a3: 0.006, a4: 1.951, a5: 0.030, a6: -0.220, a7: 1.426, finger1_proximal_joint: 0.1, finger2_proximal_joint: 0.1, finger3_proximal_joint: 0.1}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: box1, shape: box, size: [0.1, 0.1, 0.06], position: [0.7, 0, 0.33], rpy: [0, 0, 0], role: target}
  - {name: cyl2, shape: cylinder, size: [0.03, 0.4], position: [0.7, 0.09, 0.5], role: obstacle}
  - {name: cyl3, shape: cylinder, size: [0.03, 0.4], position: [0.7, -0.09, 0.5], role: obstacle}
  - {name: cyl4, shape: cylinder, size: [0.03, 0.4], position: [0.79, 0, 0.5], role: obstacle}
  - {name: cyl0, shape: cylinder, size: [0.03, 0.15], role: held, link: grasp_center, position: [0, 0, 0.02], rpy: [-1.5707963, 0, 0]}  # in the hand, along the hand's y axis
