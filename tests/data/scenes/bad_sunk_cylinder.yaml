# A cylinder sunk 4.5 cm into the table (its bottom at 0.255, the table's top at 0.3).
robot:
  file: ../../../primitives/robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.6}
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [0.65, 0, 0.33], role: target}
