# The documentation's examples (README.md and docs/*.md, blocks marked ```sh example), run by
# tools/check-examples with the built program; `ctest -L docs` runs them alone.
if(TARGET nidplan)
  add_test(NAME docs_examples
    COMMAND ${PROJECT_SOURCE_DIR}/tools/check-examples --nidplan $<TARGET_FILE:nidplan>
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # the IPPC folder CMake was given, unless NIDPLAN_IPPC_DIR says otherwise when it runs
  set_tests_properties(docs_examples PROPERTIES LABELS docs TIMEOUT 600
    ENVIRONMENT "NIDPLAN_IPPC_DEFAULT_DIR=${NIDPLAN_IPPC_DIR}")
endif()
