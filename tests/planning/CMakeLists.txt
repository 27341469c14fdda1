nidplan_test(test_planning_prada_inference SOURCES prada_inference_test.cpp DEPENDS nidplan::planning)
nidplan_test(test_planning_planners SOURCES planners_test.cpp DEPENDS nidplan::planning)
nidplan_test(test_planning_simulator SOURCES simulator_test.cpp DEPENDS nidplan::planning)
nidplan_test(test_planning_parameters SOURCES parameters_test.cpp DEPENDS nidplan::planning)
