# A cylinder and a box standing on the table; the drop tests raise them 5 cm
# (tests/support/drop_scene.h). The arm stands upright, away from the table.
robot:
  file: ../../../primitives/robots/lwr_sdh.urdf
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: a, shape: cylinder, size: [0.03, 0.15], position: [0.65, 0, 0.375], role: target}
  - {name: b, shape: box, size: [0.06, 0.06, 0.1], position: [0.8, 0.2, 0.35], role: obstacle}
