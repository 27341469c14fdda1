nidplan_module(motion
  SOURCES robot_model.cpp unclosed_element.cpp triangle_mesh.cpp mesh_file.cpp mesh_cover.cpp kinematics.cpp scene.cpp scene_writer.cpp fcl_geometry.cpp collision_world.cpp
    scene_contacts.cpp
    sphere_distance.cpp sphere_cover.cpp sphere_proximity.cpp block_tridiagonal.cpp
    aico_gauss_newton.cpp kinematic_world.cpp position_task.cpp alignment_task.cpp posture_task.cpp proximity_task.cpp
    joint_limit_task.cpp motion_problem.cpp aico_messages.cpp aico_sparse.cpp aico.cpp aico_warm_start.cpp
    trajectory_measures.cpp ompl_planner.cpp via_points.cpp motion_primitive.cpp
    motion_planner.cpp motion_report.cpp primitive_writer.cpp yaml_reader.cpp
  DEPENDS nidplan::util Eigen3::Eigen fcl urdfdom::urdfdom_model assimp::assimp yaml-cpp nidplan_ompl
          nidplan_cholmod)
