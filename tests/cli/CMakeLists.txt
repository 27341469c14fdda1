# nidplan_cli_test(NAME SOURCE): a test that runs the nidplan program (NIDPLAN_BINARY).
function(nidplan_cli_test name source)
  nidplan_test(${name} SOURCES ${source} DEPENDS nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE NIDPLAN_BINARY="$<TARGET_FILE:nidplan>")
  add_dependencies(${name} nidplan)
endfunction()

nidplan_cli_test(test_cli_plan plan_command_test.cpp)
if(TARGET nidplan_motion)
  nidplan_cli_test(test_cli_motion motion_command_test.cpp)
  nidplan_cli_test(test_cli_tune tune_command_test.cpp)
  nidplan_cli_test(test_cli_export_rules export_rules_command_test.cpp)
  nidplan_cli_test(test_cli_evaluate evaluate_command_test.cpp)
endif()
