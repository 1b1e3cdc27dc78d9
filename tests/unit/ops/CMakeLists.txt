davit_add_test(NAME test_ops SOURCES test_ops.cpp LIBS davit_ops LABELS unit)
davit_add_test(NAME test_cell_flags SOURCES test_cell_flags.cpp LIBS davit_ops LABELS unit)
