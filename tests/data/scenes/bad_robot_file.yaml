# names a robot file that does not exist
robot:
  file: ../../../primitives/robots/no_such_robot.urdf
