# The planar arm stretched along +x; a thin wall along the ray at -30 degrees, from 0.75 m to
# 1.4 m from the base, lies between the tip and a target at 1.2 m, -60 degrees. Reaching it
# needs folding the arm to pass inside the wall's end: pulling the tip straight at the target
# gets stuck on the wall.
robot:
  file: ../../../primitives/robots/planar3.urdf
objects:
  - {name: wall, shape: box, size: [0.65, 0.04, 0.3], position: [0.9310, -0.5375, 0.1],
     rpy: [0, 0, -0.5235988], role: obstacle}
