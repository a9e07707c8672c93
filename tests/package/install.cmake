# cmake -DBUILD_DIR=... -DPREFIX=... -DEXAMPLES_BUILD=... -DBINDIR=bin -DINCLUDEDIR=include
#       [-DCONFIG=...] -P install.cmake
# A fresh installation of the build tree BUILD_DIR into PREFIX, and an empty EXAMPLES_BUILD, so
# that nothing from an earlier run can make the package test pass.
foreach(var BUILD_DIR PREFIX EXAMPLES_BUILD BINDIR INCLUDEDIR)
  if(NOT ${var})
    message(FATAL_ERROR "install.cmake: pass -D${var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${PREFIX}" "${EXAMPLES_BUILD}")
set(config_args "")
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" ${config_args}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed: ${rc}")
endif()
# symdynConfig.cmake is checked by find_package in the example itself.
foreach(file ${BINDIR}/symdyn ${INCLUDEDIR}/symdyn/runtime/newton_euler.hpp)
  if(NOT EXISTS "${PREFIX}/${file}")
    message(FATAL_ERROR "the installation lacks ${file}")
  endif()
endforeach()
