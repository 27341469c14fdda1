# The planar arm stretched along x (tip sphere r 0.03 at (1.2, 0, 0.1)) with known distances.
robot:
  file: ../../../primitives/robots/planar3.urdf
  start: {j1: 0.0, j2: 0.0}
objects:
  - {name: ball, shape: sphere, size: [0.05], position: [1.4, 0, 0.1], role: target}
  - {name: crate, shape: box, size: [0.2, 0.2, 0.2], position: [0.7, 0.5, 0.1], role: obstacle}
  - {name: post, shape: cylinder, size: [0.04, 0.3], position: [0.3, -0.6, 0.1], rpy: [0, 0, 0.5]}
