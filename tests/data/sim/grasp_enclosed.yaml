# The grasp's target inside four walls 1 cm from it, as tall as it is: no finger fits between them
# and the cylinder, so no grasp holds (tests/sim/grasp_feasibility_test.cpp).
robot:
  file: ../../../primitives/robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.6}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [0.65, 0, 0.375], role: target}
  - {name: wall1, shape: box, size: [0.02, 0.12, 0.15], position: [0.6, 0, 0.375], role: obstacle}
  - {name: wall2, shape: box, size: [0.02, 0.12, 0.15], position: [0.7, 0, 0.375], role: obstacle}
  - {name: wall3, shape: box, size: [0.08, 0.02, 0.15], position: [0.65, 0.05, 0.375], role: obstacle}
  - {name: wall4, shape: box, size: [0.08, 0.02, 0.15], position: [0.65, -0.05, 0.375], role: obstacle}
