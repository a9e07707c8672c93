# Identification of the PUMA 560's base parameters (puma_identification.cpp): a standalone
# project on an installed symdyn,
#
#   cmake -S examples/identification -B build-identification -DCMAKE_PREFIX_PATH=<symdyn prefix>
#   cmake --build build-identification && ./build-identification/puma_identification
#
# and part of symdyn's own test build (tests/CMakeLists.txt adds this directory and runs it in
# ctest as example_identification).
cmake_minimum_required(VERSION 3.25)
project(symdyn_identification LANGUAGES CXX)

if(NOT TARGET symdyn::generator)
  find_package(symdyn 0.1 REQUIRED)
endif()

set(SYMDYN_IDENTIFICATION_MODEL "${CMAKE_CURRENT_SOURCE_DIR}/../../robots/puma560.yaml"
    CACHE FILEPATH "the PUMA 560 model (robots/puma560.yaml of the symdyn sources)")

# Only tau and the identification functions (REGRESSOR: --regressor).
symdyn_add_robot(TARGET puma560_identification MODEL "${SYMDYN_IDENTIFICATION_MODEL}"
                 NAMESPACE puma FUNCTIONS inverse_dynamics REGRESSOR)

add_executable(puma_identification puma_identification.cpp)
target_link_libraries(puma_identification PRIVATE puma560_identification)
target_compile_features(puma_identification PRIVATE cxx_std_17)
target_compile_options(puma_identification PRIVATE -Wall -Wextra -Wpedantic -Werror)
