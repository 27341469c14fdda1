robot:
  file: ../../../primitives/robots/planar3.urdf
objects:
  - {name: ball, shape: sphere, size: [0.05], position: [1.4, 0, 0.1]}
loop: &a [*a]
