# Benchmarks and side-by-side comparisons. They are built with the project and run by hand
# (see README, "Benchmarks"); tests never time anything.

# The nidplan program's checks of command-line numbers, for the same wording of a bad value.
add_library(nidplan_bench_options STATIC ${PROJECT_SOURCE_DIR}/tools/nidplan/option_checks.cpp)
target_include_directories(nidplan_bench_options PUBLIC ${PROJECT_SOURCE_DIR}/tools/nidplan)
target_link_libraries(nidplan_bench_options PUBLIC CLI11::CLI11)
nidplan_warnings(nidplan_bench_options)

# nidplan_bench(NAME LIBRARY...): bench/NAME.cpp, linked to the libraries and CLI11 (its
# options: bench_options.h), knowing the source tree (NIDPLAN_SOURCE_DIR, where it reads its
# inputs and writes bench/results).
function(nidplan_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} nidplan_bench_options)
  target_compile_definitions(${name} PRIVATE NIDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  nidplan_warnings(${name})
endfunction()

nidplan_bench(planner_decision_time nidplan::planning)
nidplan_bench(ippc_benchmark nidplan::planning)
if(TARGET nidplan_motion)
  nidplan_bench(motion_planners nidplan::motion)
  nidplan_bench(fcl_distance nidplan::motion)
  nidplan_bench(trajectory_solver nidplan::motion benchmark::benchmark)
endif()
if(TARGET nidplan_sim)
  nidplan_bench(physics_steps nidplan::sim benchmark::benchmark)
  # Bullet itself beside nidplan's world: the limit of README's Physics section
  nidplan_bench(bullet_cylinder_on_box nidplan::sim nidplan_bullet)
endif()
if(TARGET nidplan_tuning AND TARGET nidplan_sim)
  nidplan_bench(tuning_throughput nidplan::tuning)
endif()
if(TARGET nidplan_agent)
  nidplan_bench(integrated_loop nidplan::agent)
endif()
