# Benchmarks and side-by-side comparisons. They are built with the project and run by hand
# (see README, "Benchmarks"); tests never time anything.
add_executable(planner_decision_time planner_decision_time.cpp)
target_link_libraries(planner_decision_time PRIVATE nidplan::planning)
target_compile_definitions(planner_decision_time PRIVATE NIDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nidplan_warnings(planner_decision_time)

add_executable(ippc_benchmark ippc_benchmark.cpp)
target_link_libraries(ippc_benchmark PRIVATE nidplan::planning)
target_compile_definitions(ippc_benchmark PRIVATE NIDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nidplan_warnings(ippc_benchmark)

if(TARGET nidplan_motion)
  add_executable(motion_planners motion_planners.cpp)
  target_link_libraries(motion_planners PRIVATE nidplan::motion)
  target_compile_definitions(motion_planners PRIVATE NIDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  nidplan_warnings(motion_planners)
endif()

if(TARGET nidplan_sim)
  add_executable(physics_steps physics_steps.cpp)
  target_link_libraries(physics_steps PRIVATE nidplan::sim benchmark::benchmark)
  target_compile_definitions(physics_steps PRIVATE NIDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  nidplan_warnings(physics_steps)
endif()

if(TARGET nidplan_tuning AND TARGET nidplan_sim)
  add_executable(tuning_throughput tuning_throughput.cpp)
  target_link_libraries(tuning_throughput PRIVATE nidplan::tuning)
  target_compile_definitions(tuning_throughput PRIVATE NIDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  nidplan_warnings(tuning_throughput)
endif()

if(TARGET nidplan_motion)
  add_executable(fcl_distance fcl_distance.cpp)
  target_link_libraries(fcl_distance PRIVATE nidplan::motion)
  target_compile_definitions(fcl_distance PRIVATE NIDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  nidplan_warnings(fcl_distance)
endif()
