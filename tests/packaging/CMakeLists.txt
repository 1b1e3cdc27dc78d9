# The Debian package end to end: cpack builds it, dpkg -x unpacks it into a temporary root, the
# unpacked programs run from there, and the desktop file, metainfo, MIME type, icons and man
# page pass their validators (issue 10). Slow: cpack (strip, dpkg-shlibdeps) about a minute,
# then the bundled demo study from the unpacked tree, from scratch and again from its cache.
# Measured at load ~5 on the 2-core machine: 360 s in all (demo from scratch 345 s, from the
# cache 3.1 s); the same demo run took 47 min at load 13-15, hence the 40-minute TIMEOUT.
# DAVIT_TEST_SEED_CACHE=FILE (a cache that holds the demo, e.g. ~/.cache/davit/cache.sqlite
# after make demo) makes the first run a cached one too (seconds).
if(NOT TARGET davit)
  return()
endif()
davit_add_test(NAME test_packaging SOURCES test_packaging.cpp LIBS Qt6::Gui LABELS slow
               TIMEOUT 2400)
target_compile_definitions(test_packaging PRIVATE
  DAVIT_CPACK="${CMAKE_CPACK_COMMAND}"
  DAVIT_CPACK_CONFIG="${PROJECT_BINARY_DIR}/CPackConfig.cmake"
  DAVIT_VERSION_STRING="${PROJECT_VERSION}")
# The icon and man-page targets are defined later, in packaging/, which adds them here.
add_dependencies(test_packaging davit davit-cli)
