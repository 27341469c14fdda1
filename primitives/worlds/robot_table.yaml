# The world of domains/robot_table for `nidplan run`: the lwr_sdh arm at home beside the table,
# the cylinders a and c and the box b on it (the names are the domain's objects). The reward,
# on(a b) and home(robot), asks for a on b and the arm back home: grasp a, place it on b, home.
# a stands where grasp_1.yaml's target does, b where the place scenarios' box does, moved aside.
robot:
  file: ../robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.6}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}  # the posture home(robot) stands for (homing.yaml's target)
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: a, shape: cylinder, size: [0.03, 0.15], position: [0.65, 0, 0.375], role: target}
  - {name: b, shape: box, size: [0.1, 0.1, 0.06], position: [0.65, -0.25, 0.33], role: target}
  - {name: c, shape: cylinder, size: [0.03, 0.15], position: [0.75, 0.3, 0.375], role: obstacle}
