# End-to-end tests of the davit-cli shell (exit codes, help, version).
davit_add_test(NAME test_cli_shell SOURCES test_cli_shell.cpp LIBS Qt6::Core LABELS unit)
target_compile_definitions(test_cli_shell PRIVATE DAVIT_CLI="$<TARGET_FILE:davit-cli>")
add_dependencies(test_cli_shell davit-cli)

# Hostile input (issue 15): the cases of tests/data/inputs/cli_cases.txt and a few made here.
davit_add_test(NAME test_cli_inputs SOURCES test_cli_inputs.cpp LIBS Qt6::Core LABELS unit
               TIMEOUT 600)
target_compile_definitions(test_cli_inputs PRIVATE DAVIT_CLI="$<TARGET_FILE:davit-cli>")
add_dependencies(test_cli_inputs davit-cli)
