nidplan_module(agent
  SOURCES action_primitives.cpp integrated_loop.cpp loop_checkpoint.cpp loop_trials.cpp step_scenario.cpp
    parallel_loop_trials.cpp primitive_folder.cpp rule_export.cpp
  DEPENDS nidplan::planning nidplan::motion nidplan::sim nidplan::tuning nidplan::relational
  PRIVATE_DEPENDS yaml-cpp nlohmann_json::nlohmann_json)
