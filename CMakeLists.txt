cmake_minimum_required(VERSION 3.25)
# C is needed: VTK 9.1's package config asks for MPI's C target.
project(Davit VERSION 0.1.0 DESCRIPTION "Launch and recovery operability of small craft from ships"
        HOMEPAGE_URL "https://example.invalid/davit" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DAVIT_BUILD_TESTS "Build the test suite" ON)
option(DAVIT_BUILD_GUI "Build the Qt GUI (davit_ui, davit)" ON)
option(DAVIT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DAVIT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
set(DAVIT_SANITIZE "" CACHE STRING "Sanitizers to enable, e.g. address;undefined")
# Fuzzing (tests/fuzz, docs/validation.md "Fuzzing and sanitizers"): with clang, every target
# gets libFuzzer's coverage instrumentation and the fuzz_* programs link libFuzzer's main.
# Without it the same fuzz targets are built as plain programs for the smoke tests.
option(DAVIT_FUZZ "Build the tests/fuzz targets with clang's libFuzzer" OFF)
# CTest time limits are multiplied by this (sanitizer builds run several times slower).
set(DAVIT_TEST_TIMEOUT_FACTOR 1 CACHE STRING "Multiplier of every davit_add_test TIMEOUT")
if(DAVIT_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DAVIT_FUZZ=ON needs clang (libFuzzer): configure with the 'fuzz' preset "
                      "or -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(cmake/DavitHelpers.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
set(BLA_VENDOR OpenBLAS)
find_package(LAPACK REQUIRED)

if(DAVIT_BUILD_TESTS OR DAVIT_BUILD_GUI)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets Charts Svg OpenGL OpenGLWidgets Test)
endif()
if(DAVIT_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(core)
if(DAVIT_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(DAVIT_BUILD_TESTS)
  add_subdirectory(tests) # tests/fuzz included
elseif(DAVIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/packaging/CMakeLists.txt)
  add_subdirectory(packaging)
endif()
