nidplan_test(test_agent_integrated_loop SOURCES integrated_loop_test.cpp DEPENDS nidplan::agent)
