# Shared build helpers: compiler warnings, sanitizers, core modules and tests.

set(DAVIT_SOURCE_ROOT ${PROJECT_SOURCE_DIR})
set(DAVIT_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/tests/data)
set(DAVIT_RESOURCES_DIR ${PROJECT_SOURCE_DIR}/resources)

function(davit_set_warnings target)
  # -Wshadow=local is GCC's spelling; clang's is -Wshadow-uncaptured-local.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                                           $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
                                           $<$<CXX_COMPILER_ID:Clang>:-Wshadow-uncaptured-local>
                                           -Wnon-virtual-dtor -Wno-unknown-pragmas
                                           # GCC 12 false positives inside <string> (GCC PR105329)
                                           $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(DAVIT_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(DAVIT_SANITIZE)
    # Every report is fatal (-fno-sanitize-recover): a test or fuzz input that triggers
    # undefined behaviour fails instead of printing and passing.
    string(REPLACE ";" "," _san "${DAVIT_SANITIZE}")
    target_compile_options(${target} PRIVATE -fsanitize=${_san} -fno-sanitize-recover=all
                                             -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=${_san} -fno-sanitize-recover=all)
  endif()
  if(DAVIT_FUZZ)
    # Coverage feedback for libFuzzer in every library; only tests/fuzz links its main.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# davit_core_module(NAME mesh SOURCES a.cpp b.cpp DEPS davit_base PRIVATE_DEPS SQLite::SQLite3)
# Creates the static library davit_<NAME>. Headers are included as "<module>/<file>.h" from core/.
function(davit_core_module)
  cmake_parse_arguments(M "" "NAME" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(t davit_${M_NAME})
  if(NOT M_SOURCES)
    return() # a module with no sources yet is simply absent
  endif()
  add_library(${t} STATIC ${M_SOURCES})
  target_include_directories(${t} PUBLIC ${PROJECT_SOURCE_DIR}/core ${PROJECT_BINARY_DIR}/core)
  target_link_libraries(${t} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  set_target_properties(${t} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  davit_set_warnings(${t})
endfunction()

# The environment of a test in a sanitizer build (DAVIT_SANITIZE): stack traces on UBSan
# reports; AddressSanitizer's and LeakSanitizer's suppressions for reports inside system
# libraries (tests/sanitizers, each entry says why it is not ours).
set(DAVIT_SANITIZER_ENV)
if(DAVIT_SANITIZE)
  set(DAVIT_SANITIZER_ENV
      "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
      "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:check_initialization_order=1:suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/asan.supp"
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp:print_suppressions=0")
endif()

# davit_add_test(NAME test_x SOURCES t.cpp LIBS davit_mesh LABELS unit [GL] [TIMEOUT s])
# A Qt Test executable registered with CTest. GL tests run under xvfb-run; the others with the
# offscreen Qt platform. DAVIT_TEST_DATA and DAVIT_RESOURCES are compile definitions.
# TIMEOUT (default 300 s) is multiplied by DAVIT_TEST_TIMEOUT_FACTOR.
function(davit_add_test)
  cmake_parse_arguments(T "GL" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  set_target_properties(${T_NAME} PROPERTIES AUTOMOC ON)
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} Qt6::Test)
  target_compile_definitions(${T_NAME} PRIVATE DAVIT_TEST_DATA="${DAVIT_TEST_DATA_DIR}"
                                              DAVIT_RESOURCES="${DAVIT_RESOURCES_DIR}"
                                              DAVIT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  davit_set_warnings(${T_NAME})
  if(T_GL)
    add_test(NAME ${T_NAME} COMMAND xvfb-run -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:${T_NAME}>)
  else()
    add_test(NAME ${T_NAME} COMMAND ${T_NAME})
    set_tests_properties(${T_NAME} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  math(EXPR T_TIMEOUT "${T_TIMEOUT} * ${DAVIT_TEST_TIMEOUT_FACTOR}")
  if(DAVIT_SANITIZER_ENV)
    set_property(TEST ${T_NAME} APPEND PROPERTY ENVIRONMENT ${DAVIT_SANITIZER_ENV})
  endif()
  # Qt Test aborts a test function after QTEST_FUNCTION_TIMEOUT ms (default 5 min): give it the
  # test's own limit so that slow regression tests end by CTest's timeout, not Qt's watchdog.
  math(EXPR _qt_timeout_ms "${T_TIMEOUT} * 1000")
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
  set_property(TEST ${T_NAME} APPEND PROPERTY ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=${_qt_timeout_ms}")
endfunction()
