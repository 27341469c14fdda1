# The planar arm, and a cage round the stretched arm's tip (the sphere of radius 0.03 at
# (1.2, 0, 0.1)): link3 (radius 0.025) enters through a gap 0.055 wide, which the tip cannot
# pass. The stretched configuration is free, but no free path reaches it from outside. The walls
# meet face to face (a scene's objects may touch, not overlap).
robot:
  file: ../../../primitives/robots/planar3.urdf
  start: {j1: 1.0}
objects:
  - {name: wall_in_upper, shape: box, size: [0.04, 0.0725, 0.2], position: [1.12, 0.06375, 0.1], role: obstacle}
  - {name: wall_in_lower, shape: box, size: [0.04, 0.0725, 0.2], position: [1.12, -0.06375, 0.1], role: obstacle}
  - {name: wall_out, shape: box, size: [0.04, 0.2, 0.2], position: [1.32, 0, 0.1], role: obstacle}
  - {name: wall_top, shape: box, size: [0.16, 0.04, 0.2], position: [1.22, 0.08, 0.1], role: obstacle}
  - {name: wall_bottom, shape: box, size: [0.16, 0.04, 0.2], position: [1.22, -0.08, 0.1], role: obstacle}
