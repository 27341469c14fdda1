# where tests/support/ippc_problems.h looks for the IPPC problems unless told otherwise
add_compile_definitions(NIDPLAN_IPPC_DEFAULT_DIR="${NIDPLAN_IPPC_DIR}")

foreach(module dependencies util relational planning learning ippc motion sim tuning agent view cli docs install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
