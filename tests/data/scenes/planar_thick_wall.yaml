# The planar arm stretched along +x and the target of planar_reach.yaml (1.2 m, -60 degrees)
# behind a thick wall: 25 cm across, along the ray at -30 degrees from 0.6 m to 1.45 m from the
# base (beyond the arm's reach). The only way round is inside the wall's end, by folding the arm
# there. With planar_reach_thick_wall.yaml, AICO stops in front of it: ompl_fallback_test.cpp.
robot:
  file: ../../../primitives/robots/planar3.urdf
objects:
  - {name: wall, shape: box, size: [0.85, 0.25, 0.3], position: [0.8877, -0.5125, 0.1],
     rpy: [0, 0, -0.5235988], role: obstacle}
