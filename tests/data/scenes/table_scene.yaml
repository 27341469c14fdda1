# The big arm in front of a table with a target cylinder and an obstacle beside it.
robot:
  file: ../../../primitives/robots/lwr_sdh.urdf
  base: {position: [0, 0, 0.0], rpy: [0, 0, 0]}
  start: {a2: 0.3, a4: 0.6, knuckle: 0.5}
table: {size: [0.6, 0.8, 0.05], position: [0.75, 0, 0.475]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [0.6, 0.1, 0.575], role: target}
  - {name: cyl2, shape: cylinder, size: [0.04, 0.2], position: [0.6, -0.1, 0.6], role: obstacle}
  - {name: box1, shape: box, size: [0.1, 0.1, 0.1], position: [0.8, 0.2, 0.55], rpy: [0, 0, 0.3]}
