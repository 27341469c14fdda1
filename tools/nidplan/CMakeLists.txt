add_executable(nidplan
  main.cpp problem_input.cpp plan_command.cpp planners_command.cpp convert_command.cpp
  ippc_client_command.cpp motion_command.cpp planner_options.cpp tune_command.cpp
  export_rules_command.cpp evaluate_command.cpp motion_settings.cpp option_checks.cpp
  run_command.cpp learn_command.cpp view_command.cpp
  misspelt_option.cpp unstable_runs.cpp help_markdown.cpp)
target_link_libraries(nidplan PRIVATE
  nidplan::planning nidplan::ippc nidplan::motion nidplan::sim nidplan::tuning nidplan::agent nidplan::view nidplan::learning CLI11::CLI11 nlohmann_json::nlohmann_json)
nidplan_warnings(nidplan)
