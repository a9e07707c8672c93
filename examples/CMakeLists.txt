# symdyn examples: a standalone project that uses an installed symdyn.
#
#   cmake -S examples -B build-examples -G Ninja -DCMAKE_PREFIX_PATH=<symdyn prefix>
#   cmake --build build-examples && ./build-examples/puma_simulation
cmake_minimum_required(VERSION 3.25)
project(symdyn_examples LANGUAGES CXX)

find_package(symdyn 0.1 REQUIRED)

# Generates puma560_akb_dynamics.hpp (namespace puma) into the build directory at build time, with
# only the functions the simulation calls (FUNCTIONS: leave it out for the whole header).
symdyn_add_robot(TARGET puma MODEL puma560_akb.yaml NAMESPACE puma
                 FUNCTIONS inverse_dynamics mass_matrix gravity forward_dynamics)

add_executable(puma_simulation puma_simulation.cpp)
target_link_libraries(puma_simulation PRIVATE puma)
target_compile_features(puma_simulation PRIVATE cxx_std_17)
