# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... [-DCXX_COMPILER=...] [-DCXX_LAUNCHER=...]
#       -P install_examples.cmake
# Installs BUILD_DIR to WORK_DIR/prefix, configures and builds examples/plan_domain and
# examples/tune_primitive against that prefix, runs them on the installed domains and
# primitives, and fails unless each prints what it should.

foreach(var BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "install_examples.cmake needs -D${var}=...")
  endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# run(NAME OUTPUT_VAR COMMAND...): runs the command, fails the test (with its output) unless it
# exits 0 (or 1 when the variable ok_if_not_solved is set: nidplan's "ran, goal missed"), and
# returns its standard output.
function(run name out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 AND NOT (ok_if_not_solved AND rc EQUAL 1))
    message(FATAL_ERROR "${name} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

run("install" ignored ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# what a user gets, and not what stays private
foreach(f lib/cmake/nidplan/nidplanConfig.cmake lib/cmake/nidplan/nidplanConfigVersion.cmake
          lib/cmake/nidplan/nidplanTargets.cmake lib/libnidplan_planning.a bin/nidplan
          include/nidplan/planning/registry.h share/nidplan/primitives/homing.yaml
          share/nidplan/domains/desktop/p4/rules.dat)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install has no ${f}")
  endif()
endforeach()
file(GLOB_RECURSE private_headers RELATIVE ${SOURCE_DIR}/src ${SOURCE_DIR}/src/*.h)
foreach(h ${private_headers})
  get_filename_component(name ${h} NAME)
  file(GLOB_RECURSE installed ${prefix}/include/${name})
  if(installed)
    message(FATAL_ERROR "the private header src/${h} was installed: ${installed}")
  endif()
endforeach()

set(configure_args -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
if(CXX_COMPILER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
if(CXX_LAUNCHER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()
foreach(example plan_domain tune_primitive)
  run("configuring ${example}" ignored ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/${example}
      -B ${WORK_DIR}/${example} ${configure_args})
  # the package found must be the one just installed, not another on the machine
  file(STRINGS ${WORK_DIR}/${example}/CMakeCache.txt dir_line REGEX "^nidplan_DIR:")
  if(NOT dir_line STREQUAL "nidplan_DIR:PATH=${prefix}/lib/cmake/nidplan")
    message(FATAL_ERROR "${example} found nidplan elsewhere: ${dir_line}")
  endif()
  run("building ${example}" ignored ${CMAKE_COMMAND} --build ${WORK_DIR}/${example} -j2)
endforeach()

# every module as a component, each target linked by one program (so that every dependency
# the export names, LINK_ONLY ones included, must resolve); an unknown component refused
set(modules util relational planning learning ippc motion sim tuning agent view)
set(all_dir ${WORK_DIR}/all_modules)
file(WRITE ${all_dir}/main.cpp "#include \"nidplan/agent/integrated_loop.h\"\nint main() { return 0; }\n")
file(WRITE ${all_dir}/CMakeLists.txt "cmake_minimum_required(VERSION 3.16)
project(all_modules LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(nidplan REQUIRED COMPONENTS ${modules})
add_executable(all_modules main.cpp)
foreach(m ${modules})
  target_link_libraries(all_modules PRIVATE nidplan::\${m})
endforeach()
")
run("configuring all_modules" ignored ${CMAKE_COMMAND} -S ${all_dir} -B ${all_dir}/build
    ${configure_args})
run("building all_modules" ignored ${CMAKE_COMMAND} --build ${all_dir}/build)
file(WRITE ${WORK_DIR}/no_such_module/CMakeLists.txt "cmake_minimum_required(VERSION 3.16)
project(no_such_module LANGUAGES CXX)
find_package(nidplan REQUIRED COMPONENTS no_such_module)
")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK_DIR}/no_such_module
                        -B ${WORK_DIR}/no_such_module/build ${configure_args}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "no nidplan module no_such_module")
  message(FATAL_ERROR "find_package(nidplan COMPONENTS no_such_module) did not fail:\n${err}")
endif()

# plan_domain: PRADA on the desktop problem with four objects, with its default samples and
# with a parameter set, each against the installed nidplan program's trials of the same
# planner (the same seed, trials and steps): the same successes.
set(problem ${prefix}/share/nidplan/domains/desktop/p4)
foreach(samples default 50)
  set(assignment)
  set(option)
  if(NOT samples STREQUAL "default")
    set(assignment samples=${samples})
    set(option --samples ${samples})
  endif()
  run("plan_domain" out ${WORK_DIR}/plan_domain/plan_domain ${problem} prada ${assignment})
  message("${out}")
  if(NOT out MATCHES "^prada on ")
    message(FATAL_ERROR "plan_domain did not make the planner asked for (prada)")
  endif()
  if(NOT out MATCHES "success rate: ([0-9]+)/5 = [0-9.]+")
    message(FATAL_ERROR "plan_domain printed no success rate over 5 trials")
  endif()
  set(successes ${CMAKE_MATCH_1})
  set(ok_if_not_solved TRUE)
  run("nidplan plan" cli_out ${prefix}/bin/nidplan plan ${problem} --planner prada ${option}
      --trials 5 --max-steps 30 --quiet)
  unset(ok_if_not_solved)
  if(NOT cli_out MATCHES "prada +5 +([0-9]+)\\.[0-9]%")
    message(FATAL_ERROR "nidplan plan printed no success rate:\n${cli_out}")
  endif()
  math(EXPR cli_successes "${CMAKE_MATCH_1} * 5 / 100")
  if(NOT successes EQUAL cli_successes)
    message(FATAL_ERROR "plan_domain (${samples} samples): ${successes} of 5 trials reached the "
                        "goal, nidplan plan: ${cli_successes}")
  endif()
endforeach()

# tune_primitive: homing on one scenario, two CMA-ES generations of 6, the trajectory alone;
# against the installed nidplan program's tuning with the same settings: the same best gamma.
set(primitive ${prefix}/share/nidplan/primitives/homing.yaml)
set(scenario ${prefix}/share/nidplan/primitives/scenarios/home_1.yaml)
run("tune_primitive" out ${WORK_DIR}/tune_primitive/tune_primitive ${primitive} ${scenario} 12)
message("${out}")
if(NOT out MATCHES "homing: 12 evaluations, best gamma ([0-9.e+-]+)")
  message(FATAL_ERROR "tune_primitive did not make the 12 evaluations asked for")
endif()
set(gamma ${CMAKE_MATCH_1})
set(ok_if_not_solved TRUE)
run("nidplan tune" cli_out ${prefix}/bin/nidplan tune ${primitive} --scenarios ${scenario}
    --motion-only --evaluations 12 --restarts 1 --lambda 6 --out ${WORK_DIR}/tune)
unset(ok_if_not_solved)
if(NOT cli_out MATCHES "\\| CMA\\(1\\+6\\) \\| ([0-9.e+-]+) \\|")
  message(FATAL_ERROR "nidplan tune printed no CMA row:\n${cli_out}")
endif()
if(NOT gamma STREQUAL CMAKE_MATCH_1)
  message(FATAL_ERROR "tune_primitive's best gamma ${gamma}, nidplan tune's ${CMAKE_MATCH_1}")
endif()
# one precision per tunable of homing.yaml, each within its bounds
string(REGEX MATCHALL "precision [^\n]*" lines "${out}")
list(LENGTH lines count)
if(NOT count EQUAL 4)
  message(FATAL_ERROR "tune_primitive printed ${count} precisions, homing.yaml has 4 tunables")
endif()
foreach(line ${lines})
  if(NOT line MATCHES "= ([0-9.e+-]+) \\(bounds ([0-9.e+-]+) to ([0-9.e+-]+)\\)")
    message(FATAL_ERROR "unreadable precision line: ${line}")
  endif()
  # if() reads these as doubles, exponents included
  if(CMAKE_MATCH_1 LESS CMAKE_MATCH_2 OR CMAKE_MATCH_1 GREATER CMAKE_MATCH_3)
    message(FATAL_ERROR "a tuned precision outside its bounds: ${line}")
  endif()
endforeach()
if(NOT out MATCHES "success rate: [01]\\.[0-9][0-9]")
  message(FATAL_ERROR "tune_primitive printed no success rate")
endif()
