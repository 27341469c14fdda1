# One call into each of the six core libraries, so that a machine where CMake finds a library
# but cannot link or run it fails here, before any module needs it.
nidplan_test(test_dependencies SOURCES core_libraries_test.cpp
  DEPENDS Eigen3::Eigen fcl urdfdom::urdfdom_model nidplan_ompl nidplan_bullet nidplan_cholmod)
