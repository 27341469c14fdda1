# The first grasp of the robot_table loop (primitives/worlds/robot_table.yaml): grasp(a) from
# home, with b and c where the world has them. For `export-rules --scenarios`, so that the rate
# written into the rules is measured in the scene the loop meets, not in the six harder ones.
robot:
  file: ../../robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.6}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: a, shape: cylinder, size: [0.03, 0.15], position: [0.65, 0, 0.375], role: target}
  - {name: b, shape: box, size: [0.1, 0.1, 0.06], position: [0.65, -0.25, 0.33], role: obstacle}
  - {name: c, shape: cylinder, size: [0.03, 0.15], position: [0.75, 0.3, 0.375], role: obstacle}
