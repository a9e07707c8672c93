# Benchmark of generated dynamics against the runtime RNEA and KDL (a program, not a test): the
# PUMA 560 of the README, and the UR5, Panda, iiwa 14 and Kinova Gen3 URDFs. `cmake --build build
# --target bench_report` runs it with 10 repetitions, as built with the build type's flags and
# built with -march=native, and prints the Markdown tables of the README; the JSON results go to
# bench/bench_dynamics*.json in the build tree.
find_package(benchmark REQUIRED)
pkg_check_modules(KDL REQUIRED IMPORTED_TARGET orocos-kdl)

set(urdf ${PROJECT_SOURCE_DIR}/tests/data/urdf)
symdyn_add_robot(TARGET bench_puma560_akb MODEL ${PROJECT_SOURCE_DIR}/robots/puma560_akb.yaml)
symdyn_add_robot(TARGET bench_ur5 MODEL ${urdf}/ur5.urdf QUIET URDF_ARGS --base base_link --tip ee_link)
symdyn_add_robot(TARGET bench_panda MODEL ${urdf}/panda.urdf QUIET
                 URDF_ARGS --base panda_link0 --tip panda_link8)
symdyn_add_robot(TARGET bench_iiwa14 MODEL ${urdf}/kuka_iiwa14.urdf QUIET
                 URDF_ARGS --base base --tip iiwa_link_7)
# The Gen3's <robot name> is GEN3_URDF_V12; --name gives the header gen3_dynamics.hpp and the
# namespace gen3. EndEffector_Link (as in tests/) is the massless frame fixed to Bracelet_Link, the
# link of the 7th joint; either tip gives the same header.
symdyn_add_robot(TARGET bench_gen3 MODEL ${urdf}/kinova_gen3_7dof.urdf QUIET
                 URDF_ARGS --base base_link --tip EndEffector_Link --name gen3)
# The same file with --snap-angles 1e-5: its truncated rpy values (1.5708, 3.1416) become exact
# multiples of pi/2 (KDL is then given the same snapped model).
symdyn_add_robot(TARGET bench_gen3_snapped MODEL ${urdf}/kinova_gen3_7dof.urdf QUIET
                 URDF_ARGS --base base_link --tip EndEffector_Link --name gen3_snapped
                           --snap-angles 1e-5)

# Two builds of the same program: with the build type's flags only (what a user gets from a
# plain Release build), and with -march=native added (FMA and wider vectors for the generated
# code and the runtime RNEA; KDL is the same installed library in both).
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
set(base_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}")
string(STRIP "${base_flags}" base_flags)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native SYMDYN_HAVE_MARCH_NATIVE)
set(bench_programs bench_dynamics)
if(SYMDYN_HAVE_MARCH_NATIVE)
  list(APPEND bench_programs bench_dynamics_native)
endif()
# The KDL side, with the build type's flags in both programs (see kdl_solvers.hpp).
add_library(bench_kdl STATIC kdl_chain.cpp kdl_solvers.cpp)
target_link_libraries(bench_kdl PUBLIC symdyn_runtime PRIVATE PkgConfig::KDL)
target_compile_options(bench_kdl PRIVATE ${SYMDYN_WARNINGS})

foreach(program IN LISTS bench_programs)
  add_executable(${program} bench_dynamics.cpp)
  target_link_libraries(${program} PRIVATE bench_puma560_akb bench_ur5 bench_panda bench_iiwa14
                                           bench_gen3 bench_gen3_snapped bench_kdl symdyn_lib
                                           benchmark::benchmark)
  target_compile_options(${program} PRIVATE ${SYMDYN_WARNINGS})
  set(flags "${base_flags}")
  if(program STREQUAL "bench_dynamics_native")
    target_compile_options(${program} PRIVATE -march=native)
    set(flags "${flags} -march=native")
  endif()
  target_compile_definitions(${program} PRIVATE SYMDYN_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                SYMDYN_BENCH_FLAGS="${flags}")
endforeach()

set(report_commands)
foreach(program IN LISTS bench_programs)
  list(APPEND report_commands
       COMMAND ${program} --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
               --benchmark_out=${CMAKE_CURRENT_BINARY_DIR}/${program}.json
               --benchmark_out_format=json)
endforeach()
add_custom_target(bench_report
  ${report_commands}
  USES_TERMINAL
  VERBATIM
  COMMENT "Benchmarking generated dynamics against the runtime RNEA and KDL (10 repetitions)")

# The identification regressor against tau (bench_regressor.cpp): headers generated with
# --regressor and only inverse_dynamics besides, in namespaces breg_<name>.
symdyn_add_robot(TARGET bench_regressor_puma560_akb MODEL ${PROJECT_SOURCE_DIR}/robots/puma560_akb.yaml
                 NAMESPACE breg_puma560_akb FUNCTIONS inverse_dynamics REGRESSOR)
symdyn_add_robot(TARGET bench_regressor_puma560 MODEL ${PROJECT_SOURCE_DIR}/robots/puma560.yaml
                 NAMESPACE breg_puma560 FUNCTIONS inverse_dynamics REGRESSOR)
symdyn_add_robot(TARGET bench_regressor_panda MODEL ${urdf}/panda.urdf NAMESPACE breg_panda
                 FUNCTIONS inverse_dynamics REGRESSOR URDF_ARGS --base panda_link0 --tip panda_link8)
add_executable(bench_regressor bench_regressor.cpp)
target_link_libraries(bench_regressor PRIVATE bench_regressor_puma560_akb bench_regressor_puma560
                                              bench_regressor_panda benchmark::benchmark)
target_compile_options(bench_regressor PRIVATE ${SYMDYN_WARNINGS})

# Derivatives and batches (issue 13): bench_derivatives.cpp, the PUMA 560 (robots/puma560.yaml)
# and the Panda, with the build type's flags and with -march=native (AVX-512 on this machine:
# rt::kSimdWidth 8). `bench_derivatives_native [rounds]` prints the README's table.
symdyn_add_robot(TARGET bench_puma560 MODEL ${PROJECT_SOURCE_DIR}/robots/puma560.yaml)
set(derivative_programs bench_derivatives)
if(SYMDYN_HAVE_MARCH_NATIVE)
  list(APPEND derivative_programs bench_derivatives_native)
endif()
foreach(program IN LISTS derivative_programs)
  add_executable(${program} bench_derivatives.cpp)
  target_link_libraries(${program} PRIVATE bench_puma560 bench_panda bench_kdl symdyn_lib)
  target_compile_options(${program} PRIVATE ${SYMDYN_WARNINGS})
  set(flags "${base_flags}")
  if(program STREQUAL "bench_derivatives_native")
    target_compile_options(${program} PRIVATE -march=native)
    set(flags "${flags} -march=native")
  endif()
  target_compile_definitions(${program} PRIVATE SYMDYN_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                SYMDYN_BENCH_FLAGS="${flags}")
endforeach()
