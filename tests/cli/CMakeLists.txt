nidplan_test(test_cli_plan SOURCES plan_command_test.cpp DEPENDS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_plan PRIVATE NIDPLAN_BINARY="$<TARGET_FILE:nidplan>")
add_dependencies(test_cli_plan nidplan)
