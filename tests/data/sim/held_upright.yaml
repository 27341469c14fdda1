# The arm holding a standing cylinder (the hand's y axis, along which the fingers close across
# it, turned upright by a7), 1 cm above a box that stands on the table.
robot:
  file: ../../../primitives/robots/lwr_sdh.urdf
  start: {a2: 0.3, a4: 1.6, a6: -0.33, a7: 1.5707963}
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: box1, shape: box, size: [0.1, 0.1, 0.181], position: [0.725, 0, 0.3905], role: target}
  - {name: cyl0, shape: cylinder, size: [0.03, 0.15], role: held, link: grasp_center, position: [0, 0, 0], rpy: [-1.5707963, 0, 0]}
