# The six core libraries and the tools libraries, as Debian 12 ships them, with the
# pitfalls of its packages handled below (docs/architecture.md, "Dependencies").

find_package(Eigen3 3.3 REQUIRED NO_MODULE)               # Eigen3::Eigen
find_package(fcl 0.7 REQUIRED)                            # target fcl
find_package(urdfdom REQUIRED)                            # urdfdom::urdfdom_model

# OMPL: no imported target; link libompl itself so that missing Boost .so files do not matter.
find_package(ompl REQUIRED)
find_library(NIDPLAN_OMPL_LIBRARY NAMES ompl REQUIRED)
if(NOT TARGET nidplan_ompl)
  add_library(nidplan_ompl INTERFACE)
  target_include_directories(nidplan_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(nidplan_ompl INTERFACE ${NIDPLAN_OMPL_LIBRARY})
endif()

# Bullet: CMake's FindBullet module (Debian's config file gives relative paths).
find_package(Bullet MODULE REQUIRED)
if(NOT TARGET nidplan_bullet)
  add_library(nidplan_bullet INTERFACE)
  target_include_directories(nidplan_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
  target_link_libraries(nidplan_bullet INTERFACE ${BULLET_LIBRARIES})
endif()

# SuiteSparse / CHOLMOD: no config file and no pkg-config file on Debian 12.
find_path(NIDPLAN_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(NIDPLAN_CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(NIDPLAN_SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
if(NOT TARGET nidplan_cholmod)
  add_library(nidplan_cholmod INTERFACE)
  target_include_directories(nidplan_cholmod SYSTEM INTERFACE ${NIDPLAN_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(nidplan_cholmod INTERFACE ${NIDPLAN_CHOLMOD_LIBRARY}
                                                  ${NIDPLAN_SUITESPARSECONFIG_LIBRARY})
endif()

find_package(yaml-cpp REQUIRED)                           # yaml-cpp
find_package(nlohmann_json 3 REQUIRED)                    # nlohmann_json::nlohmann_json
find_package(CLI11 QUIET CONFIG)
if(NOT CLI11_FOUND)
  find_path(NIDPLAN_CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${NIDPLAN_CLI11_INCLUDE_DIR})
endif()
find_package(Threads REQUIRED)

if(NIDPLAN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(NIDPLAN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
