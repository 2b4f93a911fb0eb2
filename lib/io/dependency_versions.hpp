// ridgedem/io/dependency_versions.hpp — versions of the libraries this build uses (for `ridgedem info` and
// result metadata). HDF5 is asked at run time; toml++, CGAL and GSL are the versions found at configure/compile
// time (io/ does not include CGAL or GSL headers: CMake passes their versions in).
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace ridgedem::io {

/// (name, version) pairs, e.g. {"hdf5", "1.10.8"}.
std::vector<std::pair<std::string, std::string>> dependency_versions();

}  // namespace ridgedem::io
