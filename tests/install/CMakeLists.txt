# The installed package as a user meets it: install this build to a fresh prefix, build the two
# example programs against it alone, and run them on the installed data.
add_test(NAME install.examples
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_examples.cmake)
# it compiles two programs: alone, so that it does not starve the other tests
set_tests_properties(install.examples PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE)
