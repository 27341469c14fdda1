# Benchmarks and side-by-side comparisons. They are built with the project and run by hand
# (docs/benchmarks.md); tests never time anything.

# nidplan_bench(NAME LIBRARY...): bench/NAME.cpp, linked to the libraries, knowing the source
# tree (NIDPLAN_SOURCE_DIR, where it reads its inputs and writes bench/results).
function(nidplan_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_definitions(${name} PRIVATE NIDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  nidplan_warnings(${name})
endfunction()

nidplan_bench(planner_decision_time nidplan::planning)
nidplan_bench(ippc_benchmark nidplan::planning)
# the IPPC problems are found as the tests find them (tests/support/ippc_problems.h)
target_include_directories(ippc_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(ippc_benchmark PRIVATE NIDPLAN_IPPC_DEFAULT_DIR="${NIDPLAN_IPPC_DIR}")
if(TARGET nidplan_motion)
  nidplan_bench(motion_planners nidplan::motion)
  nidplan_bench(fcl_distance nidplan::motion)
  nidplan_bench(trajectory_solver nidplan::motion benchmark::benchmark)
endif()
if(TARGET nidplan_sim)
  nidplan_bench(physics_steps nidplan::sim benchmark::benchmark)
  # Bullet itself beside nidplan's world: the limit docs/physics.md describes
  nidplan_bench(bullet_cylinder_on_box nidplan::sim nidplan_bullet)
endif()
if(TARGET nidplan_tuning AND TARGET nidplan_sim)
  nidplan_bench(tuning_throughput nidplan::tuning)
endif()
if(TARGET nidplan_agent)
  nidplan_bench(integrated_loop nidplan::agent)
endif()
