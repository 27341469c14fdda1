robot:
  file: ../../../primitives/robots/planar3.urdf
objects:
  - {name: ball, shape: sphere, size: [0.05], position: [1.4, 0, 0.1]}
  - {name: foil, shape: box, size: [0.2, 1.0e-10, 0.2], position: [1.0, 0.3, 0.1]}
