# Fuzz targets of the readers (docs/validation.md "Fuzzing and sanitizers"). Each fuzz_<reader>
# is one LLVMFuzzerTestOneInput (fuzz_<reader>.cpp):
#   - DAVIT_FUZZ=ON (preset fuzz, clang): linked with libFuzzer; `make fuzz` runs each for a
#     bounded time (tests/fuzz/run.sh) over the seeds below;
#   - otherwise: linked with smoke_driver.cpp and registered with CTest as fuzz_smoke_<reader>
#     (label unit): every seed plus a fixed number of deterministic mutations.
# Seeds: the files of tests/data, resources and tests/fuzz/corpus/<reader> (regression inputs:
# minimised findings, replayed every run) and the blobs and meshes fuzz_seed_writer generates.

add_library(davit_fuzz_common STATIC fuzz_common.cpp known_findings.cpp)
target_include_directories(davit_fuzz_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(davit_fuzz_common PUBLIC davit_base Eigen3::Eigen)
davit_set_warnings(davit_fuzz_common)
if(DAVIT_FUZZ)
  target_compile_definitions(davit_fuzz_common PRIVATE DAVIT_FUZZ_LIBFUZZER)
endif()

add_executable(fuzz_seed_writer fuzz_seed_writer.cpp)
target_link_libraries(fuzz_seed_writer PRIVATE davit_store davit_mesh)
davit_set_warnings(fuzz_seed_writer)
set(_generated ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_custom_command(OUTPUT ${_generated}/stamp
                   COMMAND ${CMAKE_COMMAND} -E rm -rf ${_generated}
                   COMMAND fuzz_seed_writer ${_generated}
                   COMMAND ${CMAKE_COMMAND} -E touch ${_generated}/stamp
                   DEPENDS fuzz_seed_writer
                   COMMENT "Writing the generated fuzz seeds")
add_custom_target(fuzz_seeds ALL DEPENDS ${_generated}/stamp)
add_custom_target(fuzz_targets)
add_dependencies(fuzz_targets fuzz_seeds)

set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(_mesh_seeds ${DAVIT_TEST_DATA_DIR}/mesh ${DAVIT_TEST_DATA_DIR}/bad ${_generated}/mesh)

# davit_fuzz_target(NAME gdf LIBS davit_mesh SEEDS dir... MUTATIONS n)
function(davit_fuzz_target)
  cmake_parse_arguments(F "" "NAME;MUTATIONS" "LIBS;SEEDS" ${ARGN})
  set(t fuzz_${F_NAME})
  # tests/fuzz/findings: the reproducers of the known findings (known_findings.cpp).
  set(_seeds ${F_SEEDS} ${_corpus}/${F_NAME} ${CMAKE_CURRENT_SOURCE_DIR}/findings)
  if(DAVIT_FUZZ)
    add_executable(${t} fuzz_${F_NAME}.cpp)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${t} fuzz_${F_NAME}.cpp smoke_driver.cpp)
  endif()
  target_link_libraries(${t} PRIVATE davit_fuzz_common ${F_LIBS})
  davit_set_warnings(${t})
  add_dependencies(fuzz_targets ${t})
  # The seed folders of this target, one a line, for tests/fuzz/run.sh.
  string(REPLACE ";" "\n" _lines "${_seeds}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${t}.seeds "${_lines}\n")
  if(NOT DAVIT_FUZZ AND DAVIT_BUILD_TESTS)
    add_test(NAME fuzz_smoke_${F_NAME}
             COMMAND ${t} --mutations ${F_MUTATIONS} --seed 20240601 ${_seeds}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    math(EXPR _timeout "120 * ${DAVIT_TEST_TIMEOUT_FACTOR}")
    set_tests_properties(fuzz_smoke_${F_NAME} PROPERTIES LABELS unit TIMEOUT ${_timeout}
                         ENVIRONMENT "${DAVIT_SANITIZER_ENV}")
  endif()
endfunction()

davit_fuzz_target(NAME gdf LIBS davit_mesh SEEDS ${_mesh_seeds} MUTATIONS 20000)
davit_fuzz_target(NAME nemoh LIBS davit_mesh SEEDS ${_mesh_seeds} MUTATIONS 20000)
davit_fuzz_target(NAME stl LIBS davit_mesh SEEDS ${_mesh_seeds} MUTATIONS 20000)
davit_fuzz_target(NAME study LIBS davit_study SEEDS ${DAVIT_RESOURCES_DIR}/demo MUTATIONS 20000)
davit_fuzz_target(NAME vessel LIBS davit_motion SEEDS ${DAVIT_RESOURCES_DIR}/vessels
                  MUTATIONS 20000)
davit_fuzz_target(NAME cache_rows LIBS davit_store SEEDS ${_generated}/cache MUTATIONS 50000)
