robot:
  file: ../../../primitives/robots/lwr_sdh.urdf
objects:
  - {name: cyl0, shape: cylinder, size: [0.03, 0.15], role: held}
