# Homing: from a twisted wrist, a bar above the table.
robot:
  file: ../robots/lwr_sdh.urdf
  start: {a1: -0.183, a2: -0.136, a3: 0.006, a4: 1.951, a5: 0.030, a6: -0.220, a7: 1.426}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: bar, shape: box, size: [0.04, 0.6, 0.03], position: [0.5, 0, 0.315], rpy: [0, 0, 0], role: obstacle}
