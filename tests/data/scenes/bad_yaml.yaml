robot:
  file: ../../../primitives/robots/planar3.urdf
objects: [ {name: a
