configure_file(version.h.in ${PROJECT_BINARY_DIR}/core/base/version.h @ONLY)
davit_core_module(NAME base
  SOURCES atomic_file.cpp error.cpp feedback.cpp input_file.cpp json_reader.cpp
          library_versions.cpp log.cpp
          paths.cpp text.cpp
  DEPS Eigen3::Eigen
  PRIVATE_DEPS SQLite::SQLite3 nlohmann_json::nlohmann_json)
# The source tree's resources, used when running from the build tree.
set_source_files_properties(paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "DAVIT_SOURCE_RESOURCES=\"${DAVIT_RESOURCES_DIR}\"")
