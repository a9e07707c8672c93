# Package self-test: install symdyn into a prefix inside the build tree, then build and run the
# standalone examples/ project against that installation only (find_package(symdyn) through
# CMAKE_PREFIX_PATH), the way a user would.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/install)
set(examples_build ${CMAKE_CURRENT_BINARY_DIR}/examples-build)

add_test(NAME package_install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
                 -DEXAMPLES_BUILD=${examples_build} -DCONFIG=$<CONFIG>
                 -DBINDIR=${CMAKE_INSTALL_BINDIR} -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install.cmake)
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP symdyn_package)

# The example (and the header generated for it) must compile without a warning. A test with
# PASS_REGULAR_EXPRESSION ignores the exit code, so the pattern asks for both of the example's
# checks to report OK.
add_test(NAME package_example
         COMMAND ${CMAKE_CTEST_COMMAND}
                 --build-and-test ${PROJECT_SOURCE_DIR}/examples ${examples_build}
                 --build-generator ${CMAKE_GENERATOR}
                 --build-makeprogram ${CMAKE_MAKE_PROGRAM}
                 --build-options -DCMAKE_PREFIX_PATH=${prefix}
                                 -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
                                 -DCMAKE_BUILD_TYPE=Release
                                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                                 "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Wpedantic -Werror"
                 --test-command ${examples_build}/puma_simulation)
set_tests_properties(package_example PROPERTIES
  FIXTURES_REQUIRED symdyn_package
  PASS_REGULAR_EXPRESSION "tracking error over the last second: [0-9.e+-]+ rad \\(OK\\).*energy drift: [0-9.e+-]+ \\(OK\\)"
  TIMEOUT 600)
