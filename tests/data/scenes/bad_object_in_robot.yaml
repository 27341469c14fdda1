# A ball where the planar arm's second link lies at its start (the arm along x).
robot:
  file: ../../../primitives/robots/planar3.urdf
objects:
  - {name: ball, shape: sphere, size: [0.05], position: [0.7, 0, 0.1], role: obstacle}
