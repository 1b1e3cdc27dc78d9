# Unit tests of the mixed-precision dense LU solve (core/hydro/bem/dense_lu).
davit_add_test(NAME test_dense_lu SOURCES test_dense_lu.cpp LIBS davit_hydro LABELS unit)
