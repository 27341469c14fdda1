robot:
  file: ../../../primitives/robots/planar3.urdf
  base: 0.1
