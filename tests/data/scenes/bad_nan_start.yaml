robot:
  file: ../../../primitives/robots/planar3.urdf
  start: {j1: .nan}
