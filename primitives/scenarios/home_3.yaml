# Homing: from the right, a box under the hand.
robot:
  file: ../robots/lwr_sdh.urdf
  start: {a1: 0.335, a2: 0.357, a3: -0.847, a4: 1.816, a5: 0.398, a6: -0.449, a7: 1.235}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: box1, shape: box, size: [0.08, 0.08, 0.1], position: [0.72, -0.3, 0.35], rpy: [0, 0, 0], role: obstacle}
