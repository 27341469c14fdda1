robot:
  file: ../../../primitives/robots/planar3.urdf
  start:
    j1: 0.1
    elbow: 0.2
