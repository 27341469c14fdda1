# nidplan_module(NAME SOURCES ... DEPENDS ...)
# One static library per module, nidplan_<NAME>, with the project's warning flags, installed
# and exported as nidplan::<NAME> (nidplanTargets, see NidplanPackage.cmake).
include(GNUInstallDirs)

function(nidplan_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(NIDPLAN_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

function(nidplan_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(nidplan_${name} STATIC ${M_SOURCES})
  add_library(nidplan::${name} ALIAS nidplan_${name})
  target_include_directories(nidplan_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(nidplan_${name} PUBLIC ${M_DEPENDS} PRIVATE ${M_PRIVATE_DEPENDS})
  set_target_properties(nidplan_${name} PROPERTIES EXPORT_NAME ${name})
  if(NIDPLAN_SANITIZE)
    # instrumented objects need the sanitizers' runtime wherever the library is linked: a
    # program built against the installed package too (tests/install)
    target_link_options(nidplan_${name} INTERFACE -fsanitize=${NIDPLAN_SANITIZE})
  endif()
  nidplan_warnings(nidplan_${name})
  install(TARGETS nidplan_${name} EXPORT nidplanTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# nidplan_test(NAME SOURCES ... DEPENDS ... [LABELS ...] [PROPERTIES NAME VALUE ...]): one
# GoogleTest executable, registered with CTest; PROPERTIES are set on each of its tests.
function(nidplan_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPENDS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPENDS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    NIDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NIDPLAN_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  nidplan_warnings(${name})
  # test names start with the executable's, so `ctest -R test_motion` selects a module
  # LABELS: `ctest -L fault` runs the fault tests alone
  set(properties ${T_PROPERTIES})
  if(T_LABELS)
    list(APPEND properties LABELS "${T_LABELS}")
  endif()
  if(properties)
    list(PREPEND properties PROPERTIES)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       TEST_PREFIX "${name}." ${properties})
endfunction()
