# The planar arm with every joint fixed: nothing can move.
robot:
  file: ../robots/planar3_fixed.urdf
