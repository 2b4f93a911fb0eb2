// ridgedem/core/build_info.hpp — version, commit and compiler of this build (filled in by CMake).
#pragma once
#include <string>

namespace ridgedem::build_info {
const char* version();   ///< semantic version of the project, e.g. "0.1.0"
const char* commit();    ///< short git commit (12 hex) of the source at build time, or "unknown"
const char* compiler();  ///< compiler id and version
const char* build_type();
int eigen_version_major();
int eigen_version_minor();
int eigen_version_patch();
}  // namespace ridgedem::build_info
