# core/study: the study document and the pipeline (cache lookup -> solve -> motions -> ops).
file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(_deps davit_base)
foreach(m mesh hydro motion seaway ops store timedomain)
  if(TARGET davit_${m})
    list(APPEND _deps davit_${m})
  endif()
endforeach()
davit_core_module(NAME study
  SOURCES ${_src}
  DEPS ${_deps}
  PRIVATE_DEPS nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
