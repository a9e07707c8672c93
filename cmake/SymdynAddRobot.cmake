# symdyn_add_robot(): generate a robot's dynamics header at build time and wrap it in a target.
#
#   symdyn_add_robot(TARGET <target> MODEL <file> [NAMESPACE <ns>] [FUNCTIONS <function>...]
#                    [REGRESSOR] [IDENTIFY] [QUIET] [URDF_ARGS <arg>...])
#
#   find_package(symdyn REQUIRED)
#   symdyn_add_robot(TARGET puma MODEL puma560.yaml NAMESPACE puma)
#   target_link_libraries(app PRIVATE puma)        # app.cpp: #include "puma560_dynamics.hpp"
#
# At build time this runs
#   symdyn generate <file> --out <dir> [--namespace <ns>] [--functions <f1>,<f2>,...] [<URDF_ARGS>...]
# with <dir> = ${CMAKE_CURRENT_BINARY_DIR}/symdyn/<target>, and creates the INTERFACE library
# <target>, whose include directory is <dir> and which links symdyn::runtime. Nothing is written
# into the source tree. A relative MODEL is taken relative to ${CMAKE_CURRENT_SOURCE_DIR}.
# FUNCTIONS lists the functions of the header contract to generate (default: all), passed on as
# --functions joined by commas, e.g. FUNCTIONS inverse_dynamics mass_matrix gravity forward_dynamics
# for a large arm whose Coriolis matrices are not needed (they are the largest functions and take
# the longest to generate). The names are those of `symdyn generate --functions` (checked by the
# generator, which fails the build step for an unknown name); friction comes along when the model
# declares friction.
# REGRESSOR adds --regressor (num_base_parameters, regressor, base_parameters,
# base_parameters_from_standard, base_parameter_names); IDENTIFY adds --identify (every link's
# standard parameters XX1 .. M1 become members of Parameters). QUIET adds --quiet: the
# generator's notes (snapped round-off rotations, ignored <dynamics> of a URDF) stay out of the
# build log; errors are always printed.
# URDF_ARGS are passed to the generator as they are, e.g. URDF_ARGS --base base_link --tip ee_link.
#
# The header is regenerated when the model file or the generator binary changes. The templates
# are compiled into the generator, so a template edit is a generator change.
#
# The header is named after the model, <name>_dynamics.hpp, and CMake needs that name before the
# generator runs. It is read from the model file at configure time:
#   YAML  the top-level `name:` field;
#   URDF  `--name NAME` in URDF_ARGS if given, else <robot name="..."> made an identifier the
#         way the generator makes it ("2dof arm" -> robot_2dof_arm).
# The model file is a configure dependency, so editing its name re-runs CMake, and the build step
# fails, saying so, if the generator wrote a different name.
#
# Sets <target>_HEADER in the caller's scope (and the target property SYMDYN_HEADER) to the
# header's full path.

# Script mode, the build step's check: cmake -DSYMDYN_HEADER=<file> -P SymdynAddRobot.cmake fails,
# saying why, if the generator did not write <file>.
if(CMAKE_SCRIPT_MODE_FILE)
  if(NOT EXISTS "${SYMDYN_HEADER}")
    message(FATAL_ERROR "symdyn_add_robot: the generator did not write ${SYMDYN_HEADER}, so the "
                        "model's name differs from the one CMake read from the model file. For a "
                        "URDF, pass the name explicitly: URDF_ARGS --name NAME.")
  endif()
  return()
endif()

include_guard(GLOBAL)

# The name in the model file that the generator will use for the header.
function(_symdyn_model_name model urdf_args out_var)
  cmake_path(GET model EXTENSION LAST_ONLY ext)
  string(TOLOWER "${ext}" ext)
  if(ext STREQUAL ".urdf")
    list(FIND urdf_args "--name" at)
    if(at GREATER_EQUAL 0)
      math(EXPR at "${at} + 1")
      list(LENGTH urdf_args count)
      if(at LESS count)
        list(GET urdf_args ${at} name)
      endif()
    else()
      foreach(arg IN LISTS urdf_args)
        if(arg MATCHES "^--name=(.+)$")
          set(name "${CMAKE_MATCH_1}")
        endif()
      endforeach()
    endif()
    if(NOT DEFINED name)
      file(READ "${model}" text)
      if(text MATCHES "<robot[ \t\r\n][^>]*name[ \t\r\n]*=[ \t\r\n]*[\"']([^\"']+)[\"']")
        # The generator's identifier for a robot name: "2dof planar-arm" -> "robot_2dof_planar_arm".
        string(REGEX REPLACE "[^A-Za-z0-9_]" "_" name "${CMAKE_MATCH_1}")
        string(REGEX REPLACE "__+" "_" name "${name}")
        string(REGEX REPLACE "^_+|_+$" "" name "${name}")
        if(name STREQUAL "")
          set(name robot)
        elseif(name MATCHES "^[0-9]")
          set(name "robot_${name}")
        endif()
      endif()
    endif()
    set(why "<robot> has no name attribute and URDF_ARGS has no --name NAME")
  else()
    file(STRINGS "${model}" lines REGEX "^name[ \t]*:")
    foreach(line IN LISTS lines)
      if(line MATCHES "^name[ \t]*:[ \t]*[\"']?([A-Za-z_][A-Za-z0-9_]*)[\"']?[ \t]*(#.*)?$")
        set(name "${CMAKE_MATCH_1}")
        break()
      endif()
    endforeach()
    set(why "it has no top-level line 'name: <identifier>'")
  endif()
  if(NOT DEFINED name OR name STREQUAL "")
    message(FATAL_ERROR "symdyn_add_robot: cannot read the model's name from ${model}: ${why}. "
                        "The generated header is named <name>_dynamics.hpp.")
  endif()
  set(${out_var} "${name}" PARENT_SCOPE)
endfunction()

function(symdyn_add_robot)
  cmake_parse_arguments(PARSE_ARGV 0 arg "REGRESSOR;IDENTIFY;QUIET" "TARGET;MODEL;NAMESPACE"
                        "FUNCTIONS;URDF_ARGS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "symdyn_add_robot: unknown arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_TARGET OR NOT arg_MODEL)
    message(FATAL_ERROR "symdyn_add_robot: TARGET and MODEL are required: "
                        "symdyn_add_robot(TARGET name MODEL file [NAMESPACE ns] [FUNCTIONS f ...] "
                        "[REGRESSOR] [IDENTIFY] [QUIET] [URDF_ARGS ...])")
  endif()
  if(NOT TARGET symdyn::generator OR NOT TARGET symdyn::runtime)
    message(FATAL_ERROR "symdyn_add_robot: the targets symdyn::generator and symdyn::runtime are "
                        "not defined; call find_package(symdyn REQUIRED) first")
  endif()
  if(DEFINED arg_NAMESPACE AND arg_NAMESPACE STREQUAL "")
    message(FATAL_ERROR "symdyn_add_robot: NAMESPACE needs a value")
  endif()
  if("FUNCTIONS" IN_LIST arg_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "symdyn_add_robot: FUNCTIONS needs at least one function name, e.g. "
                        "FUNCTIONS inverse_dynamics mass_matrix (leave it out for all functions)")
  endif()

  cmake_path(ABSOLUTE_PATH arg_MODEL BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
             NORMALIZE OUTPUT_VARIABLE model)
  if(NOT EXISTS "${model}" OR IS_DIRECTORY "${model}")
    message(FATAL_ERROR "symdyn_add_robot: the model file ${model} does not exist")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${model}")

  _symdyn_model_name("${model}" "${arg_URDF_ARGS}" name)
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/symdyn/${arg_TARGET}")
  set(header "${out_dir}/${name}_dynamics.hpp")

  set(options "")
  if(arg_NAMESPACE)
    list(APPEND options --namespace "${arg_NAMESPACE}")
  endif()
  if(arg_FUNCTIONS)
    list(JOIN arg_FUNCTIONS "," functions)
    list(APPEND options --functions "${functions}")
  endif()
  if(arg_REGRESSOR)
    list(APPEND options --regressor)
  endif()
  if(arg_IDENTIFY)
    list(APPEND options --identify)
  endif()
  if(arg_QUIET)
    list(APPEND options --quiet)
  endif()
  cmake_path(RELATIVE_PATH model BASE_DIRECTORY "${CMAKE_SOURCE_DIR}" OUTPUT_VARIABLE shown)
  add_custom_command(
    OUTPUT "${header}"
    COMMAND "$<TARGET_FILE:symdyn::generator>" generate "${model}" --out "${out_dir}" ${options}
            ${arg_URDF_ARGS}
    COMMAND "${CMAKE_COMMAND}" "-DSYMDYN_HEADER=${header}" -P "${CMAKE_CURRENT_FUNCTION_LIST_FILE}"
    DEPENDS "${model}" symdyn::generator "${CMAKE_CURRENT_FUNCTION_LIST_FILE}"
    COMMENT "symdyn: generating ${name}_dynamics.hpp from ${shown}"
    VERBATIM)

  add_library(${arg_TARGET} INTERFACE "${header}")
  target_include_directories(${arg_TARGET} INTERFACE "$<BUILD_INTERFACE:${out_dir}>")
  target_link_libraries(${arg_TARGET} INTERFACE symdyn::runtime)
  set_target_properties(${arg_TARGET} PROPERTIES SYMDYN_HEADER "${header}")
  set(${arg_TARGET}_HEADER "${header}" PARENT_SCOPE)
endfunction()
