# The planar arm alone: nothing in its way.
robot:
  file: ../../../primitives/robots/planar3.urdf
  start: {j1: 0.0, j2: 0.0}
objects: []
