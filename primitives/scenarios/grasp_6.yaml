# Grasping: the target at the far edge, boxes in front.
robot:
  file: ../robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.6}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [0.9, 0.05, 0.375], role: target}
  - {name: box1, shape: box, size: [0.08, 0.08, 0.12], position: [0.72, 0.12, 0.36], rpy: [0, 0, 0.4], role: obstacle}
  - {name: box2, shape: box, size: [0.08, 0.08, 0.12], position: [0.72, -0.04, 0.36], rpy: [0, 0, -0.3], role: obstacle}
