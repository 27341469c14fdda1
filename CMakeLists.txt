cmake_minimum_required(VERSION 3.16)
project(nidplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NIDPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(NIDPLAN_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(NIDPLAN_WERROR "Treat warnings as errors" OFF)
option(NIDPLAN_FUZZ "Build the libFuzzer targets of fuzz/ (clang; instruments everything)" OFF)
# The sanitizers the whole build is compiled with (tools/test --sanitize, --tsan): e.g.
# "address,undefined" or "thread"; empty: none.
set(NIDPLAN_SANITIZE "" CACHE STRING "Sanitizers for the whole build (address,undefined; thread)")
# The IPPC competition problems, which nidplan does not ship: the tests that need them skip,
# and bench/ippc_benchmark stops, when they are missing. Relative to the repository root; the
# environment variable of the same name overrides it when the tests run (docs/planners.md).
set(NIDPLAN_IPPC_DIR "../shared/benchmarks/ippc" CACHE STRING "Folder of the IPPC problems")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(NidplanDependencies)
include(NidplanModule)

if(NIDPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "NIDPLAN_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  # the fuzzers run under both sanitizers; the suite can run in the same tree
  # (tools/test --sanitize), so one build serves both
  if(NOT NIDPLAN_SANITIZE)
    set(NIDPLAN_SANITIZE "address,undefined")
  elseif(NOT NIDPLAN_SANITIZE MATCHES "address")
    message(FATAL_ERROR "NIDPLAN_FUZZ runs under AddressSanitizer: NIDPLAN_SANITIZE must hold "
                        "address (it is ${NIDPLAN_SANITIZE})")
  endif()
  # every library the readers use is instrumented, so the fuzzer sees their branches
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(NIDPLAN_SANITIZE)
  # a report stops the test that made it, so that CTest counts it as a failure
  # -g1: the line tables the reports need, a third cheaper to compile than -g
  add_compile_options(-fsanitize=${NIDPLAN_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${NIDPLAN_SANITIZE})
  if(NIDPLAN_SANITIZE MATCHES address)
    # Eigen takes malloc as unaligned under AddressSanitizer and allocates with an offset of its
    # own, which OMPL's uninstrumented library then hands to free(): a bad free in every OMPL
    # projection. glibc's and ASan's malloc both align to 16 bytes, Eigen's default alignment.
    add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # the instrumentation misleads GCC 12's flow analysis: false "may be used uninitialized"
    # inside libstdc++'s <regex>, which -Werror would make fatal
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# Modules, lowest first (docs/architecture.md): each may use only those before it.
foreach(module util relational planning learning ippc motion sim tuning agent view)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()
add_subdirectory(tools/nidplan)
include(NidplanPackage)

if(NIDPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NIDPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(NIDPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()
