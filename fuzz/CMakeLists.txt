# libFuzzer targets, one per reader (tools/fuzz builds and runs them; docs/fuzzing.md). Built
# with -DNIDPLAN_FUZZ=ON and clang: the whole project is then compiled with the fuzzer's
# coverage instrumentation and AddressSanitizer and UndefinedBehaviorSanitizer.

function(nidplan_fuzz_target name)
  cmake_parse_arguments(F "" "" "DEPENDS" ${ARGN})
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${F_DEPENDS})
  target_compile_definitions(fuzz_${name} PRIVATE NIDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  nidplan_warnings(fuzz_${name})
endfunction()

foreach(name symbols rules state reward experience ppddl)
  nidplan_fuzz_target(${name} DEPENDS nidplan::relational)
endforeach()
nidplan_fuzz_target(ippc_xml DEPENDS nidplan::ippc)
foreach(name urdf scenario primitive)
  nidplan_fuzz_target(${name} DEPENDS nidplan::motion)
endforeach()
nidplan_fuzz_target(tune_checkpoint DEPENDS nidplan::tuning nlohmann_json::nlohmann_json)
nidplan_fuzz_target(evaluate_checkpoint DEPENDS nidplan::tuning nlohmann_json::nlohmann_json)
nidplan_fuzz_target(run_checkpoint DEPENDS nidplan::agent nlohmann_json::nlohmann_json)
