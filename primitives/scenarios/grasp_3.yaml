# Grasping: the target behind a box that hides its lower half.
robot:
  file: ../robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.6}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.2], position: [0.75, -0.05, 0.4], role: target}
  - {name: box1, shape: box, size: [0.06, 0.2, 0.1], position: [0.63, -0.05, 0.35], rpy: [0, 0, 0], role: obstacle}
