# A cylinder let go of 1.3 cm above a box, tilted 0.16 rad, as a place primitive's release
# leaves it (primitives/scenarios/place_1.yaml with reduced-budget tuned precisions); the arm
# stands upright, away from the table.
robot:
  file: ../../../primitives/robots/lwr_sdh.urdf
table: {size: [0.6, 0.9, 0.05], position: [0.75, 0, 0.275]}
objects:
  - {name: b, shape: box, size: [0.1, 0.1, 0.06], position: [0.65, -0.25, 0.33], role: target}
  - {name: a, shape: cylinder, size: [0.03, 0.15], position: [0.65, -0.25, 0.448], rpy: [0.16, 0, 0], role: target}
