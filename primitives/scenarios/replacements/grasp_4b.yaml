# grasp_4 with its two obstacles 4 cm further from the target each (12 cm instead of 8, along
# y): in grasp_4 no sampled grasp pose is collision-free and no precision vector succeeds
# (docs/tuning.md, "Which grasp scenarios admit a grasp"); here grasp poses at 322.5 degrees
# hold and succeed, and so do the hand-tuned precisions.
robot:
  file: ../../robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.6}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [0.68, 0.05, 0.375], role: target}
  - {name: cyl2, shape: cylinder, size: [0.03, 0.15], position: [0.68, 0.17, 0.375], role: obstacle}
  - {name: cyl3, shape: cylinder, size: [0.03, 0.15], position: [0.68, -0.07, 0.375], role: obstacle}
