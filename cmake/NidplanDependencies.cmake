# The six core libraries and the tools libraries, as Debian 12 ships them, with the
# pitfalls of its packages handled in NidplanLibraryDependencies.cmake (docs/architecture.md,
# "Dependencies").

macro(nidplan_find_dependency)
  find_package(${ARGN} REQUIRED)
endmacro()
# MPI (Open MPI from Debian): trials spread over the ranks of an mpirun (docs/cluster.md); on
# by default when found, and without it the program runs in one process as always.
# The C interface is used from C++ (the project enables no C), without MPI's C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON CACHE BOOL "MPI's C interface only")
find_package(MPI QUIET COMPONENTS CXX)
option(NIDPLAN_MPI "Spread trials over the processes of mpirun (Open MPI)" ${MPI_CXX_FOUND})
include(NidplanLibraryDependencies)

# the tools' own: not needed by a program that links the installed libraries
find_package(CLI11 QUIET CONFIG)
if(NOT CLI11_FOUND)
  find_path(NIDPLAN_CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${NIDPLAN_CLI11_INCLUDE_DIR})
endif()

if(NIDPLAN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(NIDPLAN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
