# `symdyn report` in a real browser (check_report.py): every bundled robot's page, and a URDF arm
# whose equations take the named-intermediate form (the UR5) and a DH table with general angles
# and joint offsets (tests/data/good/general_angles.yaml), loaded by headless Chromium with
# the network off; KaTeX must typeset every formula of the page and of `inspect --format latex`,
# and the screenshot must not be blank. Without chromium the tests are skipped (77), except with
# CI=true, where they fail: scripts/test.sh installs chromium (scripts/install-deps.sh --tests).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py)
foreach(robot ${SYMDYN_BUNDLED_ROBOTS})
  set(extra)
  if(robot STREQUAL "puma560" OR robot STREQUAL "craig_2r")
    set(extra --twice --regressor)  # the same bytes from a second run; base parameters
  endif()
  add_test(NAME report_${robot}
           COMMAND Python3::Interpreter ${check} browser --symdyn $<TARGET_FILE:symdyn>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/${robot} ${extra} robots/${robot}.yaml
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(report_${robot} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endforeach()
add_test(NAME report_ur5
         COMMAND Python3::Interpreter ${check} browser --symdyn $<TARGET_FILE:symdyn>
                 --work ${CMAKE_CURRENT_BINARY_DIR}/ur5 tests/data/urdf/ur5.urdf
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report_ur5 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
# DH angles without a closed-form cosine (unit-circle numbers), joint offsets (the "Joint
# offsets" line of inspect's LaTeX) and a prismatic joint, in the named form.
add_test(NAME report_general_angles
         COMMAND Python3::Interpreter ${check} browser --symdyn $<TARGET_FILE:symdyn>
                 --work ${CMAKE_CURRENT_BINARY_DIR}/general_angles tests/data/good/general_angles.yaml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report_general_angles PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
# Bad input: no KaTeX, bad --set values, a missing model (exit 2, one error line, nothing written).
add_test(NAME report_bad_input
         COMMAND Python3::Interpreter ${check} bad-input --symdyn $<TARGET_FILE:symdyn>
                 --work ${CMAKE_CURRENT_BINARY_DIR}/bad robots/craig_2r.yaml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
