# Homing: from low over the table, cylinders around.
robot:
  file: ../robots/lwr_sdh.urdf
  start: {a1: 0.174, a2: 0.483, a3: -0.186, a4: 1.650, a5: 0.161, a6: -0.530, a7: 1.398}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.2], position: [0.7, 0.12, 0.4], role: obstacle}
  - {name: cyl2, shape: cylinder, size: [0.03, 0.2], position: [0.7, -0.12, 0.4], role: obstacle}
  - {name: cyl3, shape: cylinder, size: [0.03, 0.2], position: [0.85, 0, 0.4], role: obstacle}
