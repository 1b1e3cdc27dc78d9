# Unit tests of the Green-function kernels (core/hydro/green). The green sources are compiled
# into the test directly so that it does not depend on the rest of davit_hydro.
file(GLOB _green_src CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/hydro/green/*.cpp)
davit_add_test(NAME test_green SOURCES test_green.cpp ${_green_src} LIBS davit_mesh LABELS unit)
target_include_directories(test_green PRIVATE ${PROJECT_SOURCE_DIR}/core)
davit_add_test(NAME test_finite_depth SOURCES test_finite_depth.cpp ${_green_src} LIBS davit_mesh
               LABELS unit)
target_include_directories(test_finite_depth PRIVATE ${PROJECT_SOURCE_DIR}/core)
davit_add_test(NAME test_strip_images SOURCES test_strip_images.cpp ${_green_src} LIBS davit_mesh
               LABELS unit)
target_include_directories(test_strip_images PRIVATE ${PROJECT_SOURCE_DIR}/core)
