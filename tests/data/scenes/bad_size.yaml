robot:
  file: ../../../primitives/robots/planar3.urdf
table: {size: [0.8, 0.8], position: [0.7, 0, 0.0]}
