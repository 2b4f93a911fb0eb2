// ridgedem/io/dependency_versions.cpp — see dependency_versions.hpp.
#include "io/dependency_versions.hpp"

#include <hdf5.h>

#include <toml++/toml.h>

#ifndef RIDGEDEM_CGAL_VERSION
#define RIDGEDEM_CGAL_VERSION "unknown"
#endif
#ifndef RIDGEDEM_GSL_VERSION
#define RIDGEDEM_GSL_VERSION "unknown"
#endif

namespace ridgedem::io {

std::vector<std::pair<std::string, std::string>> dependency_versions() {
  unsigned maj = 0, min = 0, rel = 0;
  H5get_libversion(&maj, &min, &rel);
  const std::string cgal = RIDGEDEM_CGAL_VERSION;
  const std::string gsl = RIDGEDEM_GSL_VERSION;
  return {
      {"hdf5", std::to_string(maj) + "." + std::to_string(min) + "." + std::to_string(rel)},
      {"toml++", std::to_string(TOML_LIB_MAJOR) + "." + std::to_string(TOML_LIB_MINOR) + "." +
                     std::to_string(TOML_LIB_PATCH)},
      {"cgal", cgal.empty() ? "unknown" : cgal},
      {"gsl", gsl.empty() ? "unknown" : gsl},
  };
}

}  // namespace ridgedem::io
