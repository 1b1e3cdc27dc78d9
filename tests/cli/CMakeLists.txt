# End-to-end tests of the davit-cli shell (exit codes, help, version).
davit_add_test(NAME test_cli_shell SOURCES test_cli_shell.cpp LIBS Qt6::Core LABELS unit)
target_compile_definitions(test_cli_shell PRIVATE DAVIT_CLI="$<TARGET_FILE:davit-cli>")
add_dependencies(test_cli_shell davit-cli)
# A following-sea cell at ω_e = 0 (issue 15, item 1): clean error without restraints, finite
# values with them; `motions --with` applies the alongside lines (script: omega_e_zero_test.cmake).
add_test(NAME test_cli_omega_e_zero
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:davit-cli>
                 -DDATA=${PROJECT_SOURCE_DIR}/tests/data/study/omega_e_zero
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/omega_e_zero_work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/omega_e_zero_test.cmake)
math(EXPR _timeout "300 * ${DAVIT_TEST_TIMEOUT_FACTOR}")
set_tests_properties(test_cli_omega_e_zero PROPERTIES LABELS unit TIMEOUT ${_timeout}
                     ENVIRONMENT "${DAVIT_SANITIZER_ENV}")

# Hostile input (issue 15): the cases of tests/data/inputs/cli_cases.txt and a few made here.
davit_add_test(NAME test_cli_inputs SOURCES test_cli_inputs.cpp LIBS Qt6::Core LABELS unit
               TIMEOUT 600)
target_compile_definitions(test_cli_inputs PRIVATE DAVIT_CLI="$<TARGET_FILE:davit-cli>")
add_dependencies(test_cli_inputs davit-cli)
# `davit-cli simulate` end to end (issue 21 phase 2): files and JSON keys, same seed = same
# bytes, refused inputs (script: simulate_test.cmake; tests/data/study/simulate).
add_test(NAME test_cli_simulate
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:davit-cli>
                 -DDATA=${PROJECT_SOURCE_DIR}/tests/data/study/simulate
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/simulate_work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/simulate_test.cmake)
math(EXPR _timeout "600 * ${DAVIT_TEST_TIMEOUT_FACTOR}")
set_tests_properties(test_cli_simulate PROPERTIES LABELS unit TIMEOUT ${_timeout}
                     ENVIRONMENT "${DAVIT_SANITIZER_ENV}")
