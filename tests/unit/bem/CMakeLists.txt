davit_add_test(NAME test_bem SOURCES test_bem.cpp LIBS davit_hydro LABELS unit)
davit_add_test(NAME test_field_velocity SOURCES test_field_velocity.cpp LIBS davit_hydro LABELS unit)
davit_add_test(NAME test_symmetry_edges SOURCES test_symmetry_edges.cpp LIBS davit_hydro LABELS unit)
davit_add_test(NAME test_bem_finite_depth SOURCES test_bem_finite_depth.cpp LIBS davit_hydro LABELS unit)
