nidplan_test(test_ippc_xml SOURCES xml_test.cpp DEPENDS nidplan::ippc)
nidplan_test(test_ippc_state_mapping SOURCES state_mapping_test.cpp DEPENDS nidplan::ippc)
nidplan_test(test_ippc_client SOURCES client_test.cpp DEPENDS nidplan::ippc)
if(TARGET nidplan)
  nidplan_test(test_ippc_client_command SOURCES ippc_client_command_test.cpp
    DEPENDS nidplan::ippc nlohmann_json::nlohmann_json)
  target_compile_definitions(test_ippc_client_command PRIVATE NIDPLAN_BINARY="$<TARGET_FILE:nidplan>")
  add_dependencies(test_ippc_client_command nidplan)
  # fault test: servers that stall, close mid-message, send malformed or huge XML
  nidplan_test(test_ippc_faulty_server SOURCES faulty_server_test.cpp LABELS fault)
  target_compile_definitions(test_ippc_faulty_server PRIVATE NIDPLAN_BINARY="$<TARGET_FILE:nidplan>")
  add_dependencies(test_ippc_faulty_server nidplan)
endif()
