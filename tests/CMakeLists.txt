find_package(Catch2 REQUIRED)
pkg_check_modules(KDL REQUIRED IMPORTED_TARGET orocos-kdl)
include(Catch)
find_package(Threads REQUIRED)

# Test support: KDL oracle (an independent numeric implementation) and shared helpers; chain_urdf
# writes the general n-joint chains of the scale measurements (scripts/scale_chains.sh).
add_library(symdyn_test_support STATIC
  support/chain_urdf.cpp
  support/kdl_oracle.cpp
  support/test_main.cpp
)
target_include_directories(symdyn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(symdyn_test_support PUBLIC symdyn_lib PkgConfig::KDL Catch2::Catch2)
target_compile_options(symdyn_test_support PRIVATE ${SYMDYN_WARNINGS})
target_compile_definitions(symdyn_test_support PUBLIC
  SYMDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SYMDYN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SYMDYN_CLI="$<TARGET_FILE:symdyn>")

function(symdyn_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE symdyn_test_support)
  target_compile_options(${name} PRIVATE ${SYMDYN_WARNINGS})
  add_dependencies(${name} symdyn)
  catch_discover_tests(${name} TEST_PREFIX "${name}:")
endfunction()

symdyn_test(test_yaml_loader test_yaml_loader.cpp)
symdyn_test(test_kdl_oracle test_kdl_oracle.cpp)
symdyn_test(test_newton_euler test_newton_euler.cpp)
symdyn_test(test_craig_2r test_craig_2r.cpp)
symdyn_test(test_identities test_identities.cpp)
symdyn_test(test_reference_puma test_reference_puma.cpp)
symdyn_test(test_lecture_arm test_lecture_arm.cpp)
symdyn_test(test_cli test_cli.cpp)
symdyn_test(test_urdf test_urdf.cpp)
symdyn_test(test_sin_cos test_sin_cos.cpp)
symdyn_test(test_printer test_printer.cpp)
symdyn_test(test_optimize test_optimize.cpp)
symdyn_test(test_optimizer_passes test_optimizer_passes.cpp)
symdyn_test(test_inspect_named test_inspect_named.cpp)
symdyn_test(test_crba test_crba.cpp)
symdyn_test(test_identify test_identify.cpp)
symdyn_test(test_bad_input test_bad_input.cpp)
symdyn_test(test_output test_output.cpp)
# The symdyn command's allocator, linked in as in the command.
if(SYMDYN_SMALL_ALLOC)
  symdyn_test(test_small_alloc test_small_alloc.cpp ${PROJECT_SOURCE_DIR}/generator/small_alloc.cpp)
  target_link_libraries(test_small_alloc PRIVATE Threads::Threads)
endif()
target_include_directories(test_sin_cos PRIVATE ${PROJECT_SOURCE_DIR}/generated)
add_subdirectory(codegen)
add_subdirectory(package)
add_subdirectory(report)
# The identification example (issue 12): PUMA 560 base parameters from noisy simulated torques.
add_subdirectory(${PROJECT_SOURCE_DIR}/examples/identification ${CMAKE_CURRENT_BINARY_DIR}/identification)
add_test(NAME example_identification
         COMMAND puma_identification ${CMAKE_CURRENT_BINARY_DIR}/identification/puma_identification_torques.csv)
set_tests_properties(example_identification PROPERTIES PASS_REGULAR_EXPRESSION "\nOK\n")

# generated/ must be byte-for-byte what the current generator writes.
add_test(NAME generated_up_to_date
         COMMAND ${CMAKE_COMMAND} -DSYMDYN=$<TARGET_FILE:symdyn> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated_check -DMODELS=${SYMDYN_BUNDLED_ROBOTS_CSV}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_generated.cmake)

# Every input a fuzzer crashed on (tests/data/fuzz_regressions/) ends cleanly: exit 0, or exit 2
# with an error (issue 14).
# Each input is listed (add a new one here); the script also refuses a file of the directory
# that is not listed, so that none is forgotten.
set(SYMDYN_FUZZ_REGRESSIONS asin_not_real.yaml expanded_denominator.yaml lone_reciprocal.yaml
    zero_inertia_single_link.yaml zero_power.yaml)
string(REPLACE ";" "," SYMDYN_FUZZ_REGRESSIONS_CSV "${SYMDYN_FUZZ_REGRESSIONS}")
add_test(NAME fuzz_regressions
         COMMAND ${CMAKE_COMMAND} -DSYMDYN=$<TARGET_FILE:symdyn>
                 -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/data/fuzz_regressions
                 -DINPUTS=${SYMDYN_FUZZ_REGRESSIONS_CSV}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fuzz_regressions
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_fuzz_regressions.cmake)
