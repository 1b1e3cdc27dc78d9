# core/timedomain: sources are every .cpp below this folder. Uses base, mesh, hydro (the results
# contract and the atomic file writer), motion (interpolation of coefficients) and seaway
# (spectra, spreading) - docs/dev/ARCHITECTURE.md.
file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
davit_core_module(NAME timedomain
  SOURCES ${_src}
  DEPS davit_motion davit_seaway davit_hydro
)
