# The libraries nidplan's modules link, and the INTERFACE targets nidplan_ompl, nidplan_bullet
# and nidplan_cholmod that wrap those without a usable imported target. The build includes this
# file (NidplanDependencies.cmake) and so does the installed nidplanConfig.cmake, so that a
# consumer resolves the exported targets' dependencies exactly as the build found them. The
# includer defines nidplan_find_dependency(): find_package(... REQUIRED) in the build,
# find_dependency() in the package config.

nidplan_find_dependency(Eigen3 3.3 NO_MODULE)             # Eigen3::Eigen
nidplan_find_dependency(fcl 0.7)                          # target fcl
nidplan_find_dependency(urdfdom)                          # urdfdom::urdfdom_model
nidplan_find_dependency(assimp 5)                         # assimp::assimp (robot meshes)
nidplan_find_dependency(yaml-cpp)                         # yaml-cpp
nidplan_find_dependency(nlohmann_json 3)                  # nlohmann_json::nlohmann_json
nidplan_find_dependency(Threads)
if(NIDPLAN_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)
  nidplan_find_dependency(MPI COMPONENTS CXX)  # MPI::MPI_CXX, linked by util (trial executor)
endif()

# The helper targets are IMPORTED: the exported module targets then name them as they are, and
# each consumer makes its own from what it finds here.

# OMPL: no imported target; link libompl itself so that missing Boost .so files do not matter.
nidplan_find_dependency(ompl)
find_library(NIDPLAN_OMPL_LIBRARY NAMES ompl REQUIRED)
if(NOT TARGET nidplan_ompl)
  add_library(nidplan_ompl INTERFACE IMPORTED)
  target_include_directories(nidplan_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(nidplan_ompl INTERFACE ${NIDPLAN_OMPL_LIBRARY})
endif()

# Bullet: CMake's FindBullet module (Debian's config file gives relative paths).
nidplan_find_dependency(Bullet MODULE)
if(NOT TARGET nidplan_bullet)
  add_library(nidplan_bullet INTERFACE IMPORTED)
  target_include_directories(nidplan_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
  target_link_libraries(nidplan_bullet INTERFACE ${BULLET_LIBRARIES})
endif()

# SuiteSparse / CHOLMOD: no config file and no pkg-config file on Debian 12.
find_path(NIDPLAN_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(NIDPLAN_CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(NIDPLAN_SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
if(NOT TARGET nidplan_cholmod)
  add_library(nidplan_cholmod INTERFACE IMPORTED)
  target_include_directories(nidplan_cholmod SYSTEM INTERFACE ${NIDPLAN_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(nidplan_cholmod INTERFACE ${NIDPLAN_CHOLMOD_LIBRARY}
                                                  ${NIDPLAN_SUITESPARSECONFIG_LIBRARY})
endif()
