# A cylinder standing on a box, the box on the table: every free object rests on what is
# beneath it (the cylinder on the box, not on the table).
robot:
  file: ../../../primitives/robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.6}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [0.65, 0, 0.435], role: target}
  - {name: box1, shape: box, size: [0.1, 0.1, 0.06], position: [0.65, 0, 0.33], role: obstacle}
