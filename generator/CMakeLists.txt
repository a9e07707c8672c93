# The templates are compiled into the library, so that the installed CLI needs no data files;
# a template edit rebuilds it.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp
  COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/templates/dynamics.hpp.mustache
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp -DNAME=kDynamicsTemplate
          -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/templates/dynamics.hpp.mustache ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding templates/dynamics.hpp.mustache")

# The symdyn library (model, loaders, symbolic Newton-Euler, terms, printers, emitters) and
# the thin CLI on top of it.
add_library(symdyn_lib STATIC
  src/symbols.cpp
  src/diagnostics.cpp
  src/yaml_loader.cpp
  src/sha256.cpp
  src/kinematics.cpp
  src/terms.cpp
  src/printer.cpp
  src/trig.cpp
  src/inspect.cpp
  src/load.cpp
  src/parse/expression.cpp
  src/program.cpp
  src/optimize/pipeline.cpp
  src/optimize/optimizer.cpp
  src/optimize/normalize.cpp
  src/optimize/common_products.cpp
  src/optimize/factor.cpp
  src/optimize/rescale.cpp
  src/optimize/group_coefficients.cpp
  src/optimize/inline_cancelling.cpp
  src/optimize/common_sums.cpp
  src/optimize/fold_single_use.cpp
  src/optimize/eliminate_aliases.cpp
  src/optimize/inline_absorbed.cpp
  src/optimize/trig_relations.cpp
  src/optimize/emit.cpp
  src/regroup.cpp
  src/cpp_printer.cpp
  src/codegen.cpp
  src/derivatives/derivatives.cpp
  src/identify/base_parameters.cpp
  src/identify/regressor.cpp
  src/identify/print.cpp
  src/emit.cpp
  src/verify/verify.cpp
  src/urdf_loader.cpp
  src/report/report.cpp
  src/report/latex_html.cpp
  src/report/svg.cpp
  src/report/katex.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp
)
target_include_directories(symdyn_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(symdyn_lib PUBLIC PkgConfig::GINAC symdyn::runtime fmt::fmt
                                 PRIVATE yaml-cpp PkgConfig::URDFDOM)
target_compile_options(symdyn_lib PRIVATE ${SYMDYN_WARNINGS})
target_compile_definitions(symdyn_lib PUBLIC SYMDYN_VERSION="${PROJECT_VERSION}")

# small_alloc.cpp: the command's own operator new and delete for small blocks (see the file);
# -DSYMDYN_SMALL_ALLOC=OFF keeps the C++ library's.
option(SYMDYN_SMALL_ALLOC "symdyn's size-class allocator in the symdyn command" ON)
if(SYMDYN_SMALL_ALLOC)
  add_executable(symdyn main.cpp small_alloc.cpp)
else()
  add_executable(symdyn main.cpp)
endif()
target_link_libraries(symdyn PRIVATE symdyn_lib CLI11::CLI11)
target_compile_options(symdyn PRIVATE ${SYMDYN_WARNINGS})

# The checked-in headers of the bundled robots in generated/: `update_generated` refreshes
# them (each file is written atomically); the test `generated_up_to_date` fails when one is
# stale.
set(SYMDYN_BUNDLED_ROBOTS craig_2r lecture_2link puma560 puma560_akb stanford_arm
    CACHE INTERNAL "bundled robots under robots/, as checked in under generated/")
string(REPLACE ";" "," SYMDYN_BUNDLED_ROBOTS_CSV "${SYMDYN_BUNDLED_ROBOTS}")
set(SYMDYN_BUNDLED_ROBOTS_CSV "${SYMDYN_BUNDLED_ROBOTS_CSV}" CACHE INTERNAL "")
add_custom_target(update_generated
  COMMAND ${CMAKE_COMMAND} -DSYMDYN=$<TARGET_FILE:symdyn> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUT=${PROJECT_BINARY_DIR}/generated_update -DMODELS=${SYMDYN_BUNDLED_ROBOTS_CSV}
          -DUPDATE=ON -P ${PROJECT_SOURCE_DIR}/cmake/check_generated.cmake
  DEPENDS symdyn
  COMMENT "Regenerating generated/*_dynamics.hpp"
  VERBATIM)
