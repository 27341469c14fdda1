set(NIDPLAN_UTIL_SOURCES error.cpp random.cpp atomic_file.cpp line_lexer.cpp svg_plot.cpp
  thread_pool.cpp trial_executor.cpp key_difference.cpp nearest_name.cpp parameters.cpp
  markup.cpp stop_request.cpp)
if(NIDPLAN_MPI)
  list(APPEND NIDPLAN_UTIL_SOURCES mpi_executor.cpp)
endif()
# nlohmann_json: json_integer.h (header only)
nidplan_module(util SOURCES ${NIDPLAN_UTIL_SOURCES} DEPENDS Threads::Threads nlohmann_json::nlohmann_json)
if(NIDPLAN_MPI)
  target_link_libraries(nidplan_util PRIVATE MPI::MPI_CXX)
  target_compile_definitions(nidplan_util PRIVATE NIDPLAN_HAVE_MPI=1)
endif()
