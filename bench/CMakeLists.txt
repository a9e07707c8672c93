# Benchmark of generated dynamics against the runtime RNEA and KDL (a program, not a test): the
# PUMA 560 of the README, and the UR5, Panda and iiwa 14 URDFs. `cmake --build build --target
# bench_report` runs it with 10 repetitions and prints the Markdown table of the README; the JSON
# results go to bench/bench_dynamics.json in the build tree.
find_package(benchmark REQUIRED)
pkg_check_modules(KDL REQUIRED IMPORTED_TARGET orocos-kdl)

set(urdf ${PROJECT_SOURCE_DIR}/tests/data/urdf)
symdyn_add_robot(TARGET bench_puma560_akb MODEL ${PROJECT_SOURCE_DIR}/robots/puma560_akb.yaml)
symdyn_add_robot(TARGET bench_ur5 MODEL ${urdf}/ur5.urdf URDF_ARGS --base base_link --tip ee_link)
symdyn_add_robot(TARGET bench_panda MODEL ${urdf}/panda.urdf
                 URDF_ARGS --base panda_link0 --tip panda_link8)
symdyn_add_robot(TARGET bench_iiwa14 MODEL ${urdf}/kuka_iiwa14.urdf
                 URDF_ARGS --base base --tip iiwa_link_7)

add_executable(bench_dynamics bench_dynamics.cpp kdl_chain.cpp)
target_link_libraries(bench_dynamics PRIVATE bench_puma560_akb bench_ur5 bench_panda bench_iiwa14
                                             symdyn_lib PkgConfig::KDL benchmark::benchmark)
target_compile_options(bench_dynamics PRIVATE ${SYMDYN_WARNINGS})
target_compile_definitions(bench_dynamics PRIVATE SYMDYN_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_custom_target(bench_report
  COMMAND bench_dynamics --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
          --benchmark_out=${CMAKE_CURRENT_BINARY_DIR}/bench_dynamics.json --benchmark_out_format=json
  USES_TERMINAL
  VERBATIM
  COMMENT "Benchmarking generated dynamics against the runtime RNEA and KDL (10 repetitions)")
