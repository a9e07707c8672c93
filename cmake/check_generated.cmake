# Regenerates the header of every bundled robot into OUT and fails if any byte differs from
# the checked-in copy in generated/ (proves both freshness and determinism).
# -DSYMDYN=<cli> -DSOURCE=<source dir> -DOUT=<scratch dir> -DMODELS=<a,b,c> [-DUPDATE=ON]
string(REPLACE "," ";" MODELS "${MODELS}")
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(stale "")
foreach(model IN LISTS MODELS)
  execute_process(COMMAND "${SYMDYN}" generate "${SOURCE}/robots/${model}.yaml" --out "${OUT}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "symdyn generate robots/${model}.yaml failed: ${err}")
  endif()
  set(fresh "${OUT}/${model}_dynamics.hpp")
  set(golden "${SOURCE}/generated/${model}_dynamics.hpp")
  if(UPDATE)
    file(COPY_FILE "${fresh}" "${golden}" ONLY_IF_DIFFERENT)
    continue()
  endif()
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${fresh}" "${golden}"
                  RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    list(APPEND stale "generated/${model}_dynamics.hpp")
  endif()
endforeach()
if(stale)
  message(FATAL_ERROR "stale generated headers: ${stale}\n"
                      "run `cmake --build build --target update_generated` and commit the result")
endif()
