cmake_minimum_required(VERSION 3.25)
project(symdyn VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SYMDYN_BUILD_TESTS "Build the test suite" ON)
option(SYMDYN_BUILD_BENCH "Build the benchmarks (needs libbenchmark-dev)" OFF)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

set(SYMDYN_WARNINGS -Wall -Wextra)

# Sanitizers for every target of this build, tests included (they compile the generated
# headers): -DSYMDYN_SANITIZE=address,undefined. No recovery, so that any finding fails.
set(SYMDYN_SANITIZE "" CACHE STRING "Sanitizers for all targets, e.g. address,undefined")
option(SYMDYN_FUZZ "Build the libFuzzer harnesses in fuzz/ (needs -DCMAKE_CXX_COMPILER=clang++-14)" OFF)
if(SYMDYN_SANITIZE)
  # GCC 12 with -fsanitize=address reports -Wmaybe-uninitialized inside libstdc++'s <regex>
  # (a known false positive); the normal build keeps the warning for our code.
  # -O1, ASan's usual level, after the build type's flags: the sanitized build of the whole
  # suite compiles about 1.8 times faster than at -O3 (inspect.cpp 17 s against 46 s, a
  # generated-header test 7.8 s against 12.8 s), which is what lets CI run all of it. Targets
  # that set their own level (the -O0 AutoDiff tests) keep it.
  add_compile_options(-O1 -fsanitize=${SYMDYN_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=${SYMDYN_SANITIZE})
endif()

# Header-only runtime (numeric reference RNEA, Eigen views, checks).
add_library(symdyn_runtime INTERFACE)
add_library(symdyn::runtime ALIAS symdyn_runtime)
target_include_directories(symdyn_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/runtime/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(symdyn_runtime INTERFACE Eigen3::Eigen)
target_compile_features(symdyn_runtime INTERFACE cxx_std_17)

add_subdirectory(generator)
if(SYMDYN_SANITIZE)
  # The sanitizers' start-up defaults, in every executable that links the library.
  add_library(symdyn_sanitizer_defaults OBJECT cmake/sanitizer_defaults.cpp)
  target_link_libraries(symdyn_lib INTERFACE $<TARGET_OBJECTS:symdyn_sanitizer_defaults>)
endif()
# The name users see: find_package(symdyn) exports the CLI as symdyn::generator.
add_executable(symdyn::generator ALIAS symdyn)

# symdyn_add_robot(): generated robot headers, for this build (tests, bench) and for users.
include(cmake/SymdynAddRobot.cmake)

if(SYMDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SYMDYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(SYMDYN_FUZZ)
  add_subdirectory(fuzz)
endif()

# Install and export, so that users can write find_package(symdyn): the header-only runtime as
# symdyn::runtime, the CLI as symdyn::generator and the symdyn_add_robot() function.
set(SYMDYN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/symdyn CACHE STRING
    "Installation directory of symdynConfig.cmake, relative to the prefix")
set_target_properties(symdyn_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(symdyn PROPERTIES EXPORT_NAME generator)
install(TARGETS symdyn_runtime symdyn EXPORT symdynTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY runtime/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT symdynTargets NAMESPACE symdyn:: DESTINATION ${SYMDYN_INSTALL_CMAKEDIR})

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/symdynConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/symdynConfig.cmake
                              INSTALL_DESTINATION ${SYMDYN_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/symdynConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/symdynConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/symdynConfigVersion.cmake
              cmake/SymdynAddRobot.cmake
        DESTINATION ${SYMDYN_INSTALL_CMAKEDIR})
