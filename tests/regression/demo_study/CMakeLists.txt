# The bundled demo study end to end through davit-cli, with the cache (issues 8 and 9).
davit_add_test(NAME test_demo_study SOURCES test_demo_study.cpp LIBS Qt6::Core davit_study LABELS regression slow
               TIMEOUT 2700)
target_compile_definitions(test_demo_study PRIVATE DAVIT_CLI="$<TARGET_FILE:davit-cli>")
add_dependencies(test_demo_study davit-cli)
