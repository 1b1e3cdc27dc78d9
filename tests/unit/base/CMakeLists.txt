davit_add_test(NAME test_base SOURCES test_base.cpp LIBS davit_base LABELS unit)

# core must not see Qt: compiling a core file that includes <QString> with davit_core's flags
# has to fail. The probe target is excluded from the normal build; the test builds it and
# expects failure.
add_executable(core_no_qt_probe EXCLUDE_FROM_ALL no_qt_probe.cpp)
target_link_libraries(core_no_qt_probe PRIVATE davit_core)
add_test(NAME core_has_no_qt
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target core_no_qt_probe)
set_tests_properties(core_has_no_qt PROPERTIES WILL_FAIL TRUE LABELS unit)

# Module dependency direction (docs/dev/ARCHITECTURE.md): a wrong include fails this test.
add_test(NAME core_include_directions
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
set_tests_properties(core_include_directions PROPERTIES LABELS unit)

# The strict JSON reader and the safe file reader (issue 15).
davit_add_test(NAME test_input SOURCES test_input.cpp
               LIBS davit_base nlohmann_json::nlohmann_json LABELS unit)
