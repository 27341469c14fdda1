# cmake -DPROGRAM=... [-DBAD_VALUE="--option|value"] [-DOUT=DIR] -P check_options.cmake: a bench
# program's command line as bench_options.h (or benchmark_main.h) promises it: --help lists the
# options and exits 0, an unknown option exits 2, and so does BAD_VALUE (a value its option
# refuses); none of them runs the benchmark. With OUT, each refused command line also says
# --out DIR, so that a program that wrongly went on would not write over bench/results.

execute_process(COMMAND ${PROGRAM} --help RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err TIMEOUT 30)
if(NOT rc EQUAL 0 OR NOT out MATCHES "--help|--benchmark_filter")
  message(FATAL_ERROR "${PROGRAM} --help: exit ${rc}\n${out}${err}")
endif()
set(cases "--no-such-option")
if(BAD_VALUE)
  list(APPEND cases "${BAD_VALUE}")
endif()
foreach(args IN LISTS cases)
  string(REPLACE "|" ";" args "${args}")
  if(OUT)
    set(args --out ${OUT} ${args})
  endif()
  execute_process(COMMAND ${PROGRAM} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 30)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "${PROGRAM} ${args}: exit ${rc}, not 2\n${out}${err}")
  endif()
endforeach()
