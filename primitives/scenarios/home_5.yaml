# Homing: from the far edge.
robot:
  file: ../robots/lwr_sdh.urdf
  start: {a1: -0.513, a2: 0.984, a3: 1.053, a4: 1.222, a5: -0.406, a6: -0.204, a7: 1.101}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [0.95, 0.25, 0.375], role: obstacle}
  - {name: box1, shape: box, size: [0.1, 0.3, 0.1], position: [0.62, -0.25, 0.35], rpy: [0, 0, 0], role: obstacle}
