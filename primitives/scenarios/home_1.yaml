# Homing: after a grasp in the middle of the table.
robot:
  file: ../robots/lwr_sdh.urdf
  start: {a1: 0.002, a2: 0.018, a3: -0.056, a4: 1.946, a5: -0.364, a6: -0.394, a7: 1.714}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [0.65, 0, 0.375], role: obstacle}
  - {name: cyl2, shape: cylinder, size: [0.03, 0.15], position: [0.7, 0.2, 0.375], role: obstacle}
