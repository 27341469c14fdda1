nidplan_test(test_agent_integrated_loop SOURCES integrated_loop_test.cpp DEPENDS nidplan::agent)
nidplan_test(test_agent_rule_export SOURCES rule_export_test.cpp DEPENDS nidplan::agent
  LABELS threads)
nidplan_test(test_agent_calibration SOURCES calibration_test.cpp DEPENDS nidplan::agent)
nidplan_test(test_agent_parallel_loop_trials SOURCES parallel_loop_trials_test.cpp
  DEPENDS nidplan::agent LABELS threads)
nidplan_test(test_agent_step_scenario SOURCES step_scenario_test.cpp DEPENDS nidplan::agent)
