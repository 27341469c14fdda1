# nidplan_cli_test(NAME SOURCE [LABELS ...] [PROPERTIES ...]): a test that runs the nidplan
# program (NIDPLAN_BINARY).
function(nidplan_cli_test name source)
  cmake_parse_arguments(C "" "" "LABELS;PROPERTIES" ${ARGN})
  nidplan_test(${name} SOURCES ${source} DEPENDS nlohmann_json::nlohmann_json LABELS ${C_LABELS}
               PROPERTIES ${C_PROPERTIES})
  target_compile_definitions(${name} PRIVATE NIDPLAN_BINARY="$<TARGET_FILE:nidplan>")
  add_dependencies(${name} nidplan)
endfunction()

nidplan_cli_test(test_cli_plan plan_command_test.cpp)
nidplan_cli_test(test_cli_reference cli_reference_test.cpp)
if(TARGET nidplan_motion)
  nidplan_cli_test(test_cli_motion motion_command_test.cpp)
  nidplan_cli_test(test_cli_tune tune_command_test.cpp LABELS threads)
  nidplan_cli_test(test_cli_export_rules export_rules_command_test.cpp)
  nidplan_cli_test(test_cli_evaluate evaluate_command_test.cpp LABELS threads)
  nidplan_cli_test(test_cli_run run_command_test.cpp)
  nidplan_cli_test(test_cli_run_checkpoint run_checkpoint_test.cpp LABELS fault)
  nidplan_cli_test(test_cli_learn learn_command_test.cpp)
  nidplan_cli_test(test_cli_seed_option seed_option_test.cpp)
  nidplan_cli_test(test_cli_misspelt_option misspelt_option_test.cpp)
  # mpirun -np 2 and 3 on this machine (docs/cluster.md); skips without MPI or mpirun
  set(mpi_properties)
  if(NIDPLAN_SANITIZE MATCHES address)
    # Open MPI leaks what MPI_Init_thread allocates, and its frames (built without frame
    # pointers) are reached only by the slow unwinder, which made these tests 30 to 60 times
    # slower than in Release: the ranks run without leak detection (ASan's other checks stay;
    # the code the ranks run is leak-checked in the other tests, in one process)
    set(mpi_properties ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
  nidplan_cli_test(test_cli_mpi mpi_test.cpp LABELS mpi PROPERTIES ${mpi_properties})
  if(NIDPLAN_MPI AND MPIEXEC_EXECUTABLE)
    set(NIDPLAN_MPIRUN_PATH ${MPIEXEC_EXECUTABLE})
  else()
    set(NIDPLAN_MPIRUN_PATH /usr/bin/mpirun)
  endif()
  target_compile_definitions(test_cli_mpi PRIVATE
    NIDPLAN_MPIRUN="${NIDPLAN_MPIRUN_PATH}" NIDPLAN_MPI_BUILD=$<BOOL:${NIDPLAN_MPI}>)
  # fault tests: runs killed, stopped by a signal, out of disk space
  nidplan_cli_test(test_cli_kill_resume kill_resume_test.cpp LABELS fault)
  nidplan_cli_test(test_cli_stop_signal stop_signal_test.cpp LABELS fault)
  nidplan_cli_test(test_cli_full_disk full_disk_test.cpp LABELS fault)
endif()
