# robot_table's world with its cylinder c renamed cc: the domain's c is not in the world.
robot:
  file: ../../../primitives/robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.6}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: a, shape: cylinder, size: [0.03, 0.15], position: [0.65, 0, 0.375], role: target}
  - {name: b, shape: box, size: [0.1, 0.1, 0.06], position: [0.65, -0.25, 0.33], role: target}
  - {name: cc, shape: cylinder, size: [0.03, 0.15], position: [0.75, 0.3, 0.375], role: obstacle}
