# Tests that compile GENERATED headers (issue 3, "Tests").
#
# The headers of every bundled robot are generated at build time into
# ${CMAKE_CURRENT_BINARY_DIR}/gen, so these tests always exercise the current generator.
# Everything here compiles with -Wall -Wextra -Wpedantic -Werror: a warning in a generated header
# fails the build.
#
#   codegen_contract   generated functions vs the runtime RNEA, KDL and identities; float and
#                      long double instantiations; the PUMA 560 published values; the State
#                      overloads and make_state (angle sums included)
#   codegen_autodiff   the headers instantiated with Eigen::AutoDiffScalar (compiled at -O0:
#                      AutoDiff expression templates over ~5000 operations are very slow to
#                      optimise)
#   codegen_runtime    runtime/ helpers: eigen.hpp, integrate.hpp (RK4, LLT), checks.hpp
#   codegen_chain      a general 25-joint chain generated with --functions (4 of the functions):
#                      tau, M, G and forward dynamics vs KDL, and the functions left out are absent

set(CODEGEN_ROBOTS craig_2r lecture_2link puma560 puma560_akb stanford_arm)
set(CODEGEN_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)

set(CODEGEN_HEADERS)
foreach(robot IN LISTS CODEGEN_ROBOTS)
  set(header ${CODEGEN_GEN_DIR}/${robot}_dynamics.hpp)
  add_custom_command(
    OUTPUT ${header}
    COMMAND $<TARGET_FILE:symdyn> generate ${PROJECT_SOURCE_DIR}/robots/${robot}.yaml --out ${CODEGEN_GEN_DIR}
    DEPENDS symdyn ${PROJECT_SOURCE_DIR}/robots/${robot}.yaml ${PROJECT_SOURCE_DIR}/templates/dynamics.hpp.mustache
    COMMENT "Generating ${robot}_dynamics.hpp for the codegen tests"
    VERBATIM)
  list(APPEND CODEGEN_HEADERS ${header})
endforeach()
# A test-only model whose generated functions use an angle sum with a DH offset (state.cpp).
set(header ${CODEGEN_GEN_DIR}/offset_elbow_dynamics.hpp)
add_custom_command(
  OUTPUT ${header}
  COMMAND $<TARGET_FILE:symdyn> generate ${PROJECT_SOURCE_DIR}/tests/data/good/offset_elbow.yaml --out ${CODEGEN_GEN_DIR}
  DEPENDS symdyn ${PROJECT_SOURCE_DIR}/tests/data/good/offset_elbow.yaml ${PROJECT_SOURCE_DIR}/templates/dynamics.hpp.mustache
  COMMENT "Generating offset_elbow_dynamics.hpp for the codegen tests"
  VERBATIM)
list(APPEND CODEGEN_HEADERS ${header})
add_custom_target(codegen_headers DEPENDS ${CODEGEN_HEADERS})

set(CODEGEN_WARNINGS -Wall -Wextra -Wpedantic -Werror)

# The references (runtime RNEA, KDL) and the checks, compiled once for every robot.
add_library(codegen_test_common STATIC reference.cpp contract.cpp)
target_include_directories(codegen_test_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(codegen_test_common PUBLIC symdyn_test_support)
target_compile_options(codegen_test_common PRIVATE ${CODEGEN_WARNINGS})

function(codegen_test name)
  add_executable(${name} ${ARGN})
  add_dependencies(${name} codegen_headers)
  target_include_directories(${name} PRIVATE ${CODEGEN_GEN_DIR})
  target_link_libraries(${name} PRIVATE codegen_test_common)
  target_compile_options(${name} PRIVATE ${CODEGEN_WARNINGS})
  catch_discover_tests(${name} TEST_PREFIX "${name}:")
endfunction()

codegen_test(codegen_contract
  contract_craig_2r.cpp
  contract_lecture_2link.cpp
  contract_puma560.cpp
  contract_puma560_akb.cpp
  contract_stanford_arm.cpp
  reference_puma560.cpp
  state.cpp)

codegen_test(codegen_autodiff
  autodiff.cpp
  autodiff_craig_2r.cpp
  autodiff_lecture_2link.cpp
  autodiff_puma560.cpp
  autodiff_puma560_akb.cpp
  autodiff_stanford_arm.cpp)
# After the build type's -O2/-O3, so it wins. The double, float and long double instantiations in
# codegen_contract are compiled with the build type's optimisation (and its warnings).
target_compile_options(codegen_autodiff PRIVATE -O0)

codegen_test(codegen_runtime runtime_helpers.cpp)

# A general 25-joint chain with only the four functions a simulation needs (chain.cpp against
# KDL). The URDF is chain_urdf(25) of tests/support/chain_urdf.hpp, committed; chain.cpp checks
# that it still is.
set(chain_urdf ${PROJECT_SOURCE_DIR}/tests/data/urdf_synthetic/chain25.urdf)
set(chain_header ${CODEGEN_GEN_DIR}/chain25_dynamics.hpp)
add_custom_command(
  OUTPUT ${chain_header}
  COMMAND $<TARGET_FILE:symdyn> generate ${chain_urdf} --out ${CODEGEN_GEN_DIR} --quiet
          --functions inverse_dynamics,mass_matrix,gravity,forward_dynamics
  DEPENDS symdyn ${chain_urdf} ${PROJECT_SOURCE_DIR}/templates/dynamics.hpp.mustache
  COMMENT "Generating chain25_dynamics.hpp (25 joints, 4 functions) for the codegen tests"
  VERBATIM)
add_custom_target(codegen_chain_header DEPENDS ${chain_header})
codegen_test(codegen_chain chain.cpp)
add_dependencies(codegen_chain codegen_chain_header)
target_compile_definitions(codegen_chain PRIVATE CHAIN25_HEADER="${chain_header}")
