nidplan_test(test_motion_kinematics SOURCES kinematics_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_robot_errors SOURCES robot_errors_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_scene SOURCES scene_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_collision SOURCES collision_world_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_scene_contacts SOURCES scene_contacts_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_task_maps SOURCES task_maps_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_aico SOURCES aico_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_measures SOURCES trajectory_measures_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_ompl SOURCES ompl_fallback_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_primitives SOURCES motion_primitive_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_planner SOURCES motion_planner_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_report SOURCES motion_report_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_primitive_writer SOURCES primitive_writer_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_joint_bounds SOURCES joint_bounds_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_via_points SOURCES via_points_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_sphere_distance SOURCES sphere_distance_test.cpp
             DEPENDS nidplan::motion fcl)
nidplan_test(test_motion_sphere_cover SOURCES sphere_cover_test.cpp DEPENDS nidplan::motion)
nidplan_test(test_motion_sphere_proximity SOURCES sphere_proximity_test.cpp
             DEPENDS nidplan::motion)
nidplan_test(test_motion_block_tridiagonal SOURCES block_tridiagonal_test.cpp
             DEPENDS nidplan::motion)
nidplan_test(test_motion_format_examples SOURCES format_examples_test.cpp
             DEPENDS nidplan::motion nidplan::relational)
