# Test `fuzz_regressions`: every input the fuzzers (fuzz/, scripts/fuzz.sh) ever crashed on,
# kept in tests/data/fuzz_regressions/, must now end cleanly in the CLI: `inspect` and
# `generate` each exit 0, or exit 2 with a located `error:` message. Anything else (a crash, an
# internal error, exit 1) fails the test and names the file.
#   cmake -DSYMDYN=<symdyn CLI> -DDIR=<tests/data/fuzz_regressions> -DOUT=<scratch dir> -P this
file(GLOB inputs ${DIR}/*.yaml ${DIR}/*.urdf)
list(SORT inputs)
if(NOT inputs)
  message(FATAL_ERROR "no inputs in ${DIR}")
endif()
set(failures "")
foreach(input IN LISTS inputs)
  get_filename_component(name ${input} NAME)
  foreach(command inspect generate)
    set(args ${command} ${input})
    if(command STREQUAL "generate")
      list(APPEND args --out ${OUT}/${name})
    endif()
    execute_process(COMMAND ${SYMDYN} ${args} RESULT_VARIABLE rc OUTPUT_QUIET
                    ERROR_VARIABLE err TIMEOUT 120)
    if(rc EQUAL 0)
      continue()
    elseif(rc EQUAL 2 AND err MATCHES ": error: ")
      continue()
    endif()
    string(APPEND failures "  symdyn ${command} ${name}: exit '${rc}': ${err}\n")
  endforeach()
endforeach()
list(LENGTH inputs n)
if(failures)
  message(FATAL_ERROR "fuzz regressions that do not end cleanly:\n${failures}")
endif()
message(STATUS "${n} fuzz regression inputs end cleanly (exit 0, or exit 2 with an error)")
