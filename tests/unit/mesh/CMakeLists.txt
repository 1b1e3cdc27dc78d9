davit_add_test(NAME test_mesh_io SOURCES test_mesh_io.cpp LIBS davit_mesh LABELS unit)
davit_add_test(NAME test_mesh_checks SOURCES test_mesh_checks.cpp LIBS davit_mesh LABELS unit)
davit_add_test(NAME test_waterline SOURCES test_waterline.cpp LIBS davit_mesh LABELS unit)
davit_add_test(NAME test_hydrostatics SOURCES test_hydrostatics.cpp LIBS davit_mesh LABELS unit)
davit_add_test(NAME test_generators SOURCES test_generators.cpp LIBS davit_mesh LABELS unit)

# davit-cli mesh info on every malformed file: exit code 1 and exactly one line on stderr
# naming the file (issue 3). Runs the built CLI; skipped when davit-cli is not built.
if(TARGET davit-cli)
  add_test(NAME cli_mesh_bad_files
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:davit-cli> -DBAD=${DAVIT_TEST_DATA_DIR}/bad
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_files.cmake)
  math(EXPR _timeout "120 * ${DAVIT_TEST_TIMEOUT_FACTOR}")
  set_tests_properties(cli_mesh_bad_files PROPERTIES LABELS unit TIMEOUT ${_timeout}
                       ENVIRONMENT "${DAVIT_SANITIZER_ENV}")
endif()

# Lids in the input and the limits of hostile meshes (issue 15).
davit_add_test(NAME test_lid_input SOURCES test_lid_input.cpp LIBS davit_mesh LABELS unit)
davit_add_test(NAME test_stability SOURCES test_stability.cpp LIBS davit_motion davit_mesh LABELS unit)

# Hulls graded toward a gap (issue 16): sizes in the fine zone, growth ratio, symmetry,
# displacement; the demo pair placed like the demo study passes the narrow-gap check.
davit_add_test(NAME test_generators_graded SOURCES test_generators_graded.cpp LIBS davit_mesh
               LABELS unit)
davit_add_test(NAME test_demo_gap_placement SOURCES test_demo_gap_placement.cpp
               LIBS davit_study davit_hydro davit_mesh LABELS unit)
