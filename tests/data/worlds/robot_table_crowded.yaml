# primitives/worlds/robot_table.yaml with the cylinder c moved to 9 cm from a, beside the
# path of the hand: the grasp of a knocks c over, an outcome no rule of the domain promises.
robot:
  file: ../../../primitives/robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.6}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: a, shape: cylinder, size: [0.03, 0.15], position: [0.65, 0, 0.375], role: target}
  - {name: b, shape: box, size: [0.1, 0.1, 0.06], position: [0.65, -0.25, 0.33], role: target}
  - {name: c, shape: cylinder, size: [0.03, 0.15], position: [0.58, 0.06, 0.375], role: obstacle}
