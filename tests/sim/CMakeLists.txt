nidplan_test(test_sim_physics_world SOURCES physics_world_test.cpp DEPENDS nidplan::sim)
nidplan_test(test_sim_execution SOURCES execution_test.cpp DEPENDS nidplan::sim)
nidplan_test(test_sim_observed_state SOURCES observed_state_test.cpp DEPENDS nidplan::sim)
nidplan_test(test_sim_grasp SOURCES grasp_test_test.cpp DEPENDS nidplan::sim)
