# Placing: the support box on the right, a tall cylinder between it and the hand.
robot:
  file: ../robots/lwr_sdh.urdf
  start: {a1: 0.148, a2: 0.262, a3: 0.394, a4: 1.843, a5: 0.212, a6: -0.522, a7: 1.107, finger1_proximal_joint: 0.1, finger2_proximal_joint: 0.1, finger3_proximal_joint: 0.1}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: box1, shape: box, size: [0.1, 0.1, 0.06], position: [0.62, -0.25, 0.33], rpy: [0, 0, 0], role: target}
  - {name: cyl2, shape: cylinder, size: [0.04, 0.35], position: [0.6, 0.05, 0.475], role: obstacle}
  - {name: cyl0, shape: cylinder, size: [0.03, 0.15], role: held, link: grasp_center, position: [0, 0, 0.02], rpy: [-1.5707963, 0, 0]}  # in the hand, along the hand's y axis
