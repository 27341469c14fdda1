robot:
  file: ../../../primitives/robots/planar3.urdf
objects:
  - {name: ball, shape: sphere, size: [0.05], position: [1.4, 0, 0.1]}
  - {name: far, shape: box, size: [0.2, 0.2, 0.2], position: [1.0e30, 0.3, 0.1]}
