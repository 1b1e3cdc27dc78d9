# davit_core: the computational core. Plain C++20 + Eigen; NO Qt anywhere below this folder
# (no Qt include path is given to these targets, so #include <QString> fails to compile).
# Each module is a static library davit_<module>; davit_core is the static library that
# aggregates them for the applications. Module dependency direction (docs/dev/ARCHITECTURE.md):
#   base <- mesh <- hydro <- motion;  base <- seaway;  motion, seaway <- ops;  base <- store;
#   base, mesh, hydro, motion, seaway <- timedomain;  all <- study
set(DAVIT_CORE_MODULES base mesh hydro motion seaway ops store timedomain study)
set(_present)
foreach(m IN LISTS DAVIT_CORE_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
    if(TARGET davit_${m})
      list(APPEND _present davit_${m})
    endif()
  endif()
endforeach()

add_library(davit_core STATIC davit_core.cpp)
target_link_libraries(davit_core PUBLIC ${_present})
davit_set_warnings(davit_core)
set(DAVIT_CORE_PRESENT_MODULES ${_present} PARENT_SCOPE)
