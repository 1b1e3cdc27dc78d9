# One study session for the app and the CLI (issue 18): a reduced copy of the demo run through
# the GUI's session adapter and through `davit-cli run`, every grid compared byte for byte, then
# a limits and a sea-state what-if in the GUI against CLI runs of the edited study.
davit_add_test(NAME test_session_cli SOURCES test_session_cli.cpp LIBS davit_ui LABELS gui
               TIMEOUT 300)
target_compile_definitions(test_session_cli PRIVATE DAVIT_CLI="$<TARGET_FILE:davit-cli>")
add_dependencies(test_session_cli davit-cli)
