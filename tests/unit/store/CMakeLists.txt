# Tests of core/store. store_writer_helper is the child process of the crash, concurrency and
# CLI tests (no Qt); it links sqlite3 itself for its test-only VFS shim (kill_vfs.h), which is
# never part of Davit (davit_store keeps sqlite3 PRIVATE).
davit_add_test(NAME test_store SOURCES test_store.cpp LIBS davit_store LABELS unit)
# Checksums, damaged files of tests/data/cache, migration to schema 3, read-only use (issue 15).
davit_add_test(NAME test_store_integrity SOURCES test_store_integrity.cpp LIBS davit_store
               LABELS unit)

add_executable(store_writer_helper store_writer_helper.cpp kill_vfs.cpp)
target_link_libraries(store_writer_helper PRIVATE davit_store SQLite::SQLite3)
davit_set_warnings(store_writer_helper)

davit_add_test(NAME test_store_crash SOURCES test_store_crash.cpp LIBS davit_store
               LABELS unit TIMEOUT 120)
target_compile_definitions(test_store_crash PRIVATE
                           STORE_HELPER="$<TARGET_FILE:store_writer_helper>")
add_dependencies(test_store_crash store_writer_helper)

# Kill at every file-changing call of a run (test_store_kill.cpp): one CTest entry per
# pre-state and write mode (a few hundred kills each), so that each stays well within its limit.
add_executable(test_store_kill test_store_kill.cpp)
set_target_properties(test_store_kill PROPERTIES AUTOMOC ON)
target_link_libraries(test_store_kill PRIVATE davit_store Qt6::Test)
target_compile_definitions(test_store_kill PRIVATE
                           STORE_HELPER="$<TARGET_FILE:store_writer_helper>")
davit_set_warnings(test_store_kill)
add_dependencies(test_store_kill store_writer_helper)
# The limits of these plain add_test entries scale with DAVIT_TEST_TIMEOUT_FACTOR like those of
# davit_add_test, and a sanitizer build gives them its environment too.
math(EXPR _kill_timeout "120 * ${DAVIT_TEST_TIMEOUT_FACTOR}")
foreach(_case newFile newFileTornWrites schema2File schema2FileTornWrites)
  add_test(NAME test_store_crash_kill_${_case} COMMAND test_store_kill ${_case})
  set_tests_properties(test_store_crash_kill_${_case} PROPERTIES LABELS unit
                       TIMEOUT ${_kill_timeout} ENVIRONMENT
                       "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=${_kill_timeout}000")
  if(DAVIT_SANITIZER_ENV)
    set_property(TEST test_store_crash_kill_${_case} APPEND PROPERTY ENVIRONMENT
                 ${DAVIT_SANITIZER_ENV})
  endif()
endforeach()

# davit-cli db end to end (script: cli_db_test.cmake).
add_test(NAME test_store_cli
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:davit-cli>
                 -DHELPER=$<TARGET_FILE:store_writer_helper>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_db_work
                 -DDATA=${PROJECT_SOURCE_DIR}/tests/data/cache
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_db_test.cmake)
math(EXPR _timeout "120 * ${DAVIT_TEST_TIMEOUT_FACTOR}")
set_tests_properties(test_store_cli PROPERTIES LABELS unit TIMEOUT ${_timeout}
                     ENVIRONMENT "${DAVIT_SANITIZER_ENV}")

# davit-cli run on a damaged and on a read-only cache (script: cache_run_test.cmake).
add_test(NAME test_store_cli_run
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:davit-cli>
                 -DHELPER=$<TARGET_FILE:store_writer_helper>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_run_work
                 -DSTUDY=${PROJECT_SOURCE_DIR}/tests/data/cache/tiny_study/study.davit
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cache_run_test.cmake)
math(EXPR _timeout "240 * ${DAVIT_TEST_TIMEOUT_FACTOR}")
set_tests_properties(test_store_cli_run PROPERTIES LABELS unit TIMEOUT ${_timeout}
                     ENVIRONMENT "${DAVIT_SANITIZER_ENV}")
