# Homing: from the left, an obstacle beside the hand.
robot:
  file: ../robots/lwr_sdh.urdf
  start: {a1: 0.148, a2: 0.262, a3: 0.394, a4: 1.843, a5: 0.212, a6: -0.522, a7: 1.107}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [0.6, 0.35, 0.375], role: obstacle}
  - {name: cyl2, shape: cylinder, size: [0.03, 0.2], position: [0.5, 0.12, 0.4], role: obstacle}
