# Benchmarks and side-by-side comparisons. They are built with the project and run by hand
# (docs/benchmarks.md); tests never time anything, they only check each program's command
# line (check_options.cmake).

# The nidplan program's checks of command-line numbers, for the same wording of a bad value.
add_library(nidplan_bench_options STATIC ${PROJECT_SOURCE_DIR}/tools/nidplan/option_checks.cpp)
target_include_directories(nidplan_bench_options PUBLIC ${PROJECT_SOURCE_DIR}/tools/nidplan)
target_link_libraries(nidplan_bench_options PUBLIC CLI11::CLI11 nidplan::util)
nidplan_warnings(nidplan_bench_options)

# nidplan_bench(NAME LIBRARY... [GOOGLE_BENCHMARK] [BAD_VALUE "--option|value"]): bench/NAME.cpp,
# linked to the libraries and CLI11 (its options: bench_options.h), knowing the source tree
# (NIDPLAN_SOURCE_DIR, where it reads its inputs and writes bench/results); BAD_VALUE is a
# command line (words split at |) that the program must refuse; GOOGLE_BENCHMARK: its flags are
# google-benchmark's (benchmark_main.h), it writes no files.
function(nidplan_bench name)
  cmake_parse_arguments(B "GOOGLE_BENCHMARK" "BAD_VALUE" "" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${B_UNPARSED_ARGUMENTS} nidplan_bench_options)
  target_compile_definitions(${name} PRIVATE NIDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  nidplan_warnings(${name})
  if(NIDPLAN_BUILD_TESTS)
    # --help, an unknown option and a refused value, without running the benchmark
    set(out)
    if(NOT B_GOOGLE_BENCHMARK)
      set(out -DOUT=${CMAKE_CURRENT_BINARY_DIR}/options-${name})
    endif()
    add_test(NAME bench.${name}.options
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${name}> "-DBAD_VALUE=${B_BAD_VALUE}"
                     ${out} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_options.cmake)
  endif()
endfunction()

nidplan_bench(planner_decision_time nidplan::planning BAD_VALUE "--repeats|0")
nidplan_bench(ippc_benchmark nidplan::planning BAD_VALUE "--budget|soon")
# the IPPC problems are found as the tests find them (tests/support/ippc_problems.h)
target_include_directories(ippc_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(ippc_benchmark PRIVATE NIDPLAN_IPPC_DEFAULT_DIR="${NIDPLAN_IPPC_DIR}")
if(TARGET nidplan_motion)
  nidplan_bench(motion_planners nidplan::motion BAD_VALUE "--aico|no_such_setting=1")
  nidplan_bench(fcl_distance nidplan::motion BAD_VALUE "extra")
  nidplan_bench(trajectory_solver nidplan::motion benchmark::benchmark GOOGLE_BENCHMARK
                BAD_VALUE "--benchmark_no_such_flag=1")
endif()
if(TARGET nidplan_sim)
  nidplan_bench(physics_steps nidplan::sim benchmark::benchmark GOOGLE_BENCHMARK)
  # Bullet itself beside nidplan's world: the limit docs/physics.md describes
  nidplan_bench(bullet_cylinder_on_box nidplan::sim nidplan_bullet BAD_VALUE "extra")
endif()
if(TARGET nidplan_tuning)
  nidplan_bench(noisy_fitness nidplan::tuning BAD_VALUE "--seeds|0")
endif()
if(TARGET nidplan_tuning AND TARGET nidplan_sim)
  nidplan_bench(tuning_throughput nidplan::tuning BAD_VALUE "--threads|-1")
  nidplan_bench(physics_agreement nidplan::tuning BAD_VALUE "--scenes|0")
  nidplan_bench(grasp_feasibility nidplan::tuning BAD_VALUE "--azimuths|0")
  if(NIDPLAN_MPI)
    # 1 against 2 ranks, the round trip, the cluster model (docs/cluster.md)
    nidplan_bench(mpi_scaling nidplan::tuning BAD_VALUE "--repeats|0")
    target_compile_definitions(mpi_scaling PRIVATE NIDPLAN_BINARY="$<TARGET_FILE:nidplan>"
                                                   NIDPLAN_MPIRUN="${MPIEXEC_EXECUTABLE}")
    add_dependencies(mpi_scaling nidplan)
  endif()
endif()
if(TARGET nidplan_agent AND NIDPLAN_MPI)
  # run --trials in one process, on 2 ranks and on 2 threads (docs/cluster.md)
  nidplan_bench(loop_trials_scaling nidplan::util BAD_VALUE "--trials|0")
  target_compile_definitions(loop_trials_scaling PRIVATE NIDPLAN_BINARY="$<TARGET_FILE:nidplan>"
                                                         NIDPLAN_MPIRUN="${MPIEXEC_EXECUTABLE}")
  add_dependencies(loop_trials_scaling nidplan)
endif()
if(TARGET nidplan_agent)
  nidplan_bench(integrated_loop nidplan::agent BAD_VALUE "--variant|robust=no/such/file.yaml")
  if(NIDPLAN_BUILD_TESTS)
    # a --variant is run beside the three built in, under its name (one trial of each)
    add_test(NAME bench.integrated_loop.variant
             COMMAND integrated_loop --trials 1 --noise 0 --variant
                     "second hand=${PROJECT_SOURCE_DIR}/primitives/grasp_cylinder.tuned-by-hand.yaml"
                     --out ${CMAKE_CURRENT_BINARY_DIR}/variant-integrated_loop)
    set_tests_properties(bench.integrated_loop.variant PROPERTIES
                         PASS_REGULAR_EXPRESSION "second hand +noise 0.00: goal 1/1")
  endif()
endif()
# the readers on very large inputs it generates: time and peak memory (docs/benchmarks.md)
nidplan_bench(limits nidplan::planning BAD_VALUE "--rules|0")
