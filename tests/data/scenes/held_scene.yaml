# The big arm holding a cylinder in its hand (a place action's start), above a box.
robot:
  file: ../../../primitives/robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.6}
  home: {a2: 0.3, a4: 1.6, a6: -0.6}
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: box1, shape: box, size: [0.1, 0.1, 0.06], position: [0.65, 0, 0.33], role: target}
  - {name: cyl0, shape: cylinder, size: [0.03, 0.15], role: held, link: grasp_center, position: [0, 0, 0.02], rpy: [-1.5707963, 0, 0]}
