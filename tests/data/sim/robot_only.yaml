# The arm alone, at q = 0; tests add the objects they need where the hand will be.
robot:
  file: ../../../primitives/robots/lwr_sdh.urdf
