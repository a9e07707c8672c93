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
#   codegen_derivatives, codegen_derivatives_autodiff, codegen_simd, codegen_simd_native
#                      the derivative functions and the SIMD batches (issue 13; at the end)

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

# Issue "Trust": the odd but legitimate models of tests/data/good (a symbolic angle inside a
# length, other functions of the parameters, massless links) against the RNEA and KDL
# (trust_models.cpp), and the generated code under NaN, Inf and a singular M (bad_numbers.cpp).
set(TRUST_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen_trust)
set(TRUST_HEADERS)
foreach(model angle_in_length parameter_functions massless_link massless_middle)
  set(header ${TRUST_GEN_DIR}/${model}_dynamics.hpp)
  set(functions inverse_dynamics,mass_matrix,gravity,forward_dynamics)
  if(model STREQUAL "massless_link")  # M singular: no forward dynamics (asking for it is an error)
    set(functions inverse_dynamics,mass_matrix,gravity)
  endif()
  add_custom_command(
    OUTPUT ${header}
    COMMAND $<TARGET_FILE:symdyn> generate ${PROJECT_SOURCE_DIR}/tests/data/good/${model}.yaml
            --out ${TRUST_GEN_DIR} --quiet --functions ${functions}
    DEPENDS symdyn ${PROJECT_SOURCE_DIR}/tests/data/good/${model}.yaml ${PROJECT_SOURCE_DIR}/templates/dynamics.hpp.mustache
    COMMENT "Generating ${model}_dynamics.hpp for codegen_trust"
    VERBATIM)
  list(APPEND TRUST_HEADERS ${header})
endforeach()
add_custom_target(codegen_trust_headers DEPENDS ${TRUST_HEADERS})
codegen_test(codegen_trust trust_models.cpp bad_numbers.cpp)
add_dependencies(codegen_trust codegen_trust_headers)
target_include_directories(codegen_trust PRIVATE ${TRUST_GEN_DIR})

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

# Derivatives (issue 13): inverse_dynamics_derivatives, forward_dynamics_derivatives and
# gravity_derivatives of every bundled robot and the Panda URDF (panda_link0 -> panda_link8)
# against central differences of the runtime RNEA and KDL (codegen_derivatives) and against
# AutoDiffScalar through the generated tau, G and forward dynamics (codegen_derivatives_autodiff,
# at -O0 like codegen_autodiff); derivatives.hpp says what is checked.
set(panda_header ${CODEGEN_GEN_DIR}/panda_dynamics.hpp)
add_custom_command(
  OUTPUT ${panda_header}
  COMMAND $<TARGET_FILE:symdyn> generate ${PROJECT_SOURCE_DIR}/tests/data/urdf/panda.urdf
          --base panda_link0 --tip panda_link8 --out ${CODEGEN_GEN_DIR} --quiet
  DEPENDS symdyn ${PROJECT_SOURCE_DIR}/tests/data/urdf/panda.urdf ${PROJECT_SOURCE_DIR}/templates/dynamics.hpp.mustache
  COMMENT "Generating panda_dynamics.hpp for the codegen tests"
  VERBATIM)
add_custom_target(codegen_panda_header DEPENDS ${panda_header})
codegen_test(codegen_derivatives derivatives_robots.cpp derivatives.cpp)
add_dependencies(codegen_derivatives codegen_panda_header)
codegen_test(codegen_derivatives_autodiff derivatives_autodiff.cpp derivatives.cpp)
add_dependencies(codegen_derivatives_autodiff codegen_panda_header)
target_compile_options(codegen_derivatives_autodiff PRIVATE -O0)

# Identification (issue 12): every bundled robot and the URDF arms generated with --regressor
# (and only inverse_dynamics besides) into gen_regressor/, each in its own namespace reg_<name>;
# regressor.hpp says what is checked. craig_2r is also generated with --identify (its standard
# parameters as members of Parameters) for regressor_identify.cpp.
set(REGRESSOR_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen_regressor)
set(REGRESSOR_HEADERS)
function(regressor_header stem model)
  set(header ${REGRESSOR_GEN_DIR}/${stem}_dynamics.hpp)
  add_custom_command(
    OUTPUT ${header}
    COMMAND $<TARGET_FILE:symdyn> generate ${PROJECT_SOURCE_DIR}/${model} ${ARGN} --quiet
            --out ${REGRESSOR_GEN_DIR} --namespace reg_${stem} --functions inverse_dynamics
            --regressor
    DEPENDS symdyn ${PROJECT_SOURCE_DIR}/${model} ${PROJECT_SOURCE_DIR}/templates/dynamics.hpp.mustache
    COMMENT "Generating ${stem}_dynamics.hpp with --regressor"
    VERBATIM)
  set(REGRESSOR_HEADERS ${REGRESSOR_HEADERS} ${header} PARENT_SCOPE)
endfunction()
foreach(robot IN LISTS CODEGEN_ROBOTS)
  regressor_header(${robot} robots/${robot}.yaml)
endforeach()
regressor_header(panda tests/data/urdf/panda.urdf --base panda_link0 --tip panda_link8 --name panda)
regressor_header(ur5 tests/data/urdf/ur5.urdf --base base_link --tip ee_link --name ur5)
regressor_header(ur10 tests/data/urdf/ur10.urdf --base base_link --tip ee_link --name ur10)
regressor_header(iiwa14 tests/data/urdf/kuka_iiwa14_mg_benchmark_urdfdom.urdf --base base --tip iiwa_link_7 --name iiwa14)
regressor_header(gen3 tests/data/urdf/kinova_gen3_7dof.urdf --base base_link --tip EndEffector_Link --name gen3)
regressor_header(cartpole tests/data/urdf/cartpole.urdf --base slideBar --tip pole --name cartpole)
regressor_header(acrobot tests/data/urdf/acrobot.urdf --base base_link --tip lower_link --name acrobot)
regressor_header(branched_torso tests/data/urdf_synthetic/branched_torso.urdf --name branched_torso)
set(header ${REGRESSOR_GEN_DIR}/identify/craig_2r_dynamics.hpp)
add_custom_command(
  OUTPUT ${header}
  COMMAND $<TARGET_FILE:symdyn> generate ${PROJECT_SOURCE_DIR}/robots/craig_2r.yaml
          --out ${REGRESSOR_GEN_DIR}/identify --namespace ident_craig_2r --identify --regressor
          --functions inverse_dynamics
  DEPENDS symdyn ${PROJECT_SOURCE_DIR}/robots/craig_2r.yaml ${PROJECT_SOURCE_DIR}/templates/dynamics.hpp.mustache
  COMMENT "Generating craig_2r_dynamics.hpp with --identify --regressor"
  VERBATIM)
list(APPEND REGRESSOR_HEADERS ${header})
add_custom_target(codegen_regressor_headers DEPENDS ${REGRESSOR_HEADERS})
add_executable(codegen_regressor regressor.cpp regressor_identify.cpp
  regressor_craig_2r.cpp regressor_lecture_2link.cpp regressor_puma560.cpp
  regressor_puma560_akb.cpp regressor_stanford_arm.cpp regressor_panda.cpp regressor_ur5.cpp
  regressor_ur10.cpp regressor_iiwa14.cpp regressor_gen3.cpp regressor_cartpole.cpp
  regressor_acrobot.cpp regressor_branched_torso.cpp)
add_dependencies(codegen_regressor codegen_regressor_headers)
target_include_directories(codegen_regressor PRIVATE ${REGRESSOR_GEN_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(codegen_regressor PRIVATE symdyn_test_support)
target_compile_options(codegen_regressor PRIVATE ${CODEGEN_WARNINGS})
catch_discover_tests(codegen_regressor TEST_PREFIX "codegen_regressor:")

# The SIMD scalar and batches (runtime/include/symdyn/runtime/simd.hpp) on every generated
# function used above, Simd<2>, <4> and <8>, within 2 ulp of double: with the build type's flags
# (codegen_simd) and with -march=native -ffp-contract=off (codegen_simd_native, AVX-512 where the
# machine has it; without -ffp-contract=off scalar and vector code may be contracted into FMAs
# differently).
codegen_test(codegen_simd simd.cpp)
add_dependencies(codegen_simd codegen_panda_header)
# Simd<4> passed by value without AVX: GCC's note that the ABI changed in GCC 4.6 is not about
# our code (both sides are compiled by the same compiler).
target_compile_options(codegen_simd PRIVATE -Wno-psabi)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native SYMDYN_TESTS_HAVE_MARCH_NATIVE)
if(SYMDYN_TESTS_HAVE_MARCH_NATIVE)
  codegen_test(codegen_simd_native simd.cpp)
  add_dependencies(codegen_simd_native codegen_panda_header)
  target_compile_options(codegen_simd_native PRIVATE -march=native -ffp-contract=off)
endif()

# inverse_dynamics_derivatives has one body per vector width (derivatives.hpp, lane_jacobian),
# chosen by the instruction set; codegen_derivatives above, with the build type's flags, checks
# the 2-lane one (SSE2) against KDL and the runtime RNEA. codegen_lanes compares with it the
# 8-lane body (lanes_wide.cpp with -march=native: AVX-512 on a machine that has it) and the
# 4-lane one (lanes_avx.cpp, -march=native -mno-avx512f: AVX), of the PUMA 560 and the Panda
# (and of a 10-joint chain, against its own 2-lane body),
# each from its own copy of the headers (namespaces lanes8_*, lanes4_*: the same template
# compiled with other flags would be another definition of one function). No Eigen there: its
# alignment would differ between the translation units.
if(SYMDYN_TESTS_HAVE_MARCH_NATIVE)
  check_cxx_compiler_flag("-march=native -mno-avx512f" SYMDYN_TESTS_HAVE_NO_AVX512)
endif()
if(SYMDYN_TESTS_HAVE_MARCH_NATIVE AND SYMDYN_TESTS_HAVE_NO_AVX512)
  set(LANES_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen_lanes)
  set(lanes_headers)
  foreach(copy lanes8 lanes4)
    set(header ${LANES_GEN_DIR}/${copy}/puma560_dynamics.hpp)
    add_custom_command(
      OUTPUT ${header}
      COMMAND $<TARGET_FILE:symdyn> generate ${PROJECT_SOURCE_DIR}/robots/puma560.yaml --quiet
              --out ${LANES_GEN_DIR}/${copy} --namespace ${copy}_puma560
              --functions inverse_dynamics,inverse_dynamics_derivatives
      DEPENDS symdyn ${PROJECT_SOURCE_DIR}/robots/puma560.yaml ${PROJECT_SOURCE_DIR}/templates/dynamics.hpp.mustache
      COMMENT "Generating ${copy}/puma560_dynamics.hpp"
      VERBATIM)
    list(APPEND lanes_headers ${header})
    set(header ${LANES_GEN_DIR}/${copy}/panda_dynamics.hpp)
    add_custom_command(
      OUTPUT ${header}
      COMMAND $<TARGET_FILE:symdyn> generate ${PROJECT_SOURCE_DIR}/tests/data/urdf/panda.urdf
              --base panda_link0 --tip panda_link8 --quiet --out ${LANES_GEN_DIR}/${copy}
              --namespace ${copy}_panda --functions inverse_dynamics,inverse_dynamics_derivatives
      DEPENDS symdyn ${PROJECT_SOURCE_DIR}/tests/data/urdf/panda.urdf ${PROJECT_SOURCE_DIR}/templates/dynamics.hpp.mustache
      COMMENT "Generating ${copy}/panda_dynamics.hpp"
      VERBATIM)
    list(APPEND lanes_headers ${header})
  endforeach()
  # Ten joints: two vectors of outputs with 8 lanes, three with 4 and five with 2 (lanes2, the
  # build type's flags).
  foreach(copy lanes8 lanes4 lanes2)
    set(header ${LANES_GEN_DIR}/${copy}/chain10_dynamics.hpp)
    add_custom_command(
      OUTPUT ${header}
      COMMAND $<TARGET_FILE:symdyn> generate ${PROJECT_SOURCE_DIR}/tests/data/urdf_synthetic/chain25.urdf
              --tip l10 --name chain10 --quiet --out ${LANES_GEN_DIR}/${copy}
              --namespace ${copy}_chain10 --functions inverse_dynamics,inverse_dynamics_derivatives
      DEPENDS symdyn ${PROJECT_SOURCE_DIR}/tests/data/urdf_synthetic/chain25.urdf
              ${PROJECT_SOURCE_DIR}/templates/dynamics.hpp.mustache
      COMMENT "Generating ${copy}/chain10_dynamics.hpp"
      VERBATIM)
    list(APPEND lanes_headers ${header})
  endforeach()
  add_custom_target(codegen_lanes_headers DEPENDS ${lanes_headers})
  codegen_test(codegen_lanes lanes.cpp lanes_wide.cpp lanes_avx.cpp)
  add_dependencies(codegen_lanes codegen_lanes_headers codegen_panda_header)
  target_include_directories(codegen_lanes PRIVATE ${LANES_GEN_DIR})
  set_source_files_properties(lanes_wide.cpp PROPERTIES COMPILE_OPTIONS "-march=native;-ffp-contract=off")
  set_source_files_properties(lanes_avx.cpp PROPERTIES
                              COMPILE_OPTIONS "-march=native;-mno-avx512f;-ffp-contract=off")
endif()
