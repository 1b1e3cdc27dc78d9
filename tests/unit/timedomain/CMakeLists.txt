# Time-domain tests (core/timedomain). The panel-method bodies of td_test_bodies.h take a few
# seconds per process.
davit_add_test(NAME test_retardation SOURCES test_retardation.cpp
               LIBS davit_timedomain davit_hydro LABELS unit)
davit_add_test(NAME test_cummins SOURCES test_cummins.cpp
               LIBS davit_timedomain davit_hydro LABELS unit)
# Eight 100-minute records of the box barge (about a minute).
davit_add_test(NAME test_td_linear_limit SOURCES test_linear_limit.cpp
               LIBS davit_timedomain davit_hydro LABELS unit TIMEOUT 600)
davit_add_test(NAME test_irregular_sea SOURCES test_irregular_sea.cpp
               LIBS davit_timedomain LABELS unit)
