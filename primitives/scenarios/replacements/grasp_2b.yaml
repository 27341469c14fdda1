# grasp_2 with its obstacle cyl2 4 cm further in front of the target (12 cm instead of 8, on the
# same line): in grasp_2 no sampled grasp pose holds and no precision vector succeeds
# (docs/tuning.md, "Which grasp scenarios admit a grasp"); here both do.
robot:
  file: ../../robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.6}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [0.7, 0.15, 0.375], role: target}
  - {name: cyl2, shape: cylinder, size: [0.03, 0.15], position: [0.584, 0.121, 0.375], role: obstacle}
  - {name: cyl3, shape: cylinder, size: [0.03, 0.15], position: [0.85, -0.15, 0.375], role: obstacle}
