# Gap damping lid (issue 5): two boxes a small gap apart. See the header of test_gap_lid.cpp.
davit_add_test(NAME test_gap_lid SOURCES test_gap_lid.cpp LIBS davit_hydro LABELS regression
               TIMEOUT 200)
