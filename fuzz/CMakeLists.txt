# libFuzzer harnesses (issue 14): -DSYMDYN_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14; see
# README "Fuzzing and sanitizers" and scripts/fuzz.sh. The symdyn library is compiled with coverage
# instrumentation and ASan + UBSan; GiNaC, CLN, yaml-cpp and urdfdom come from Debian and are
# not instrumented.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SYMDYN_FUZZ=ON needs clang with libFuzzer, e.g. "
                      "-DCMAKE_CXX_COMPILER=clang++-14 (Debian: clang-14, libclang-rt-14-dev)")
endif()

set(SYMDYN_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all
                           -fno-omit-frame-pointer)
target_compile_options(symdyn_lib PRIVATE -fsanitize=fuzzer-no-link ${SYMDYN_FUZZ_SANITIZERS})
# Whatever links the library (the CLI, tests) needs the sanitizer runtimes.
target_link_options(symdyn_lib INTERFACE -fsanitize=address,undefined)

set(SYMDYN_FUZZ_HARNESSES yaml urdf pipeline)
foreach(h IN LISTS SYMDYN_FUZZ_HARNESSES)
  add_executable(fuzz_${h} fuzz_${h}.cpp harness.hpp ${PROJECT_SOURCE_DIR}/cmake/sanitizer_defaults.cpp)
  target_link_libraries(fuzz_${h} PRIVATE symdyn_lib)
  target_compile_options(fuzz_${h} PRIVATE ${SYMDYN_WARNINGS} -fsanitize=fuzzer
                                           ${SYMDYN_FUZZ_SANITIZERS})
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
add_custom_target(fuzz_harnesses DEPENDS fuzz_yaml fuzz_urdf fuzz_pipeline)
