// `ridgedem info` — build and environment facts; with a case file (once io/ exists) the resolved case.
#include <omp.h>

#include <iostream>

#include "cli/args.hpp"
#include "core/build_info.hpp"

namespace ridgedem::cli {
namespace {

int run_info(const std::vector<std::string>& argv) {
  Args args("info", argv, {}, {});
  args.expect_positional(0, 0, "");
  std::cout << "ridgedem " << build_info::version() << "\n"
            << "commit      " << build_info::commit() << "\n"
            << "compiler    " << build_info::compiler() << "\n"
            << "build type  " << build_info::build_type() << "\n"
            << "eigen       " << build_info::eigen_version_major() << "." << build_info::eigen_version_minor() << "."
            << build_info::eigen_version_patch() << "\n"
            << "openmp      " << _OPENMP << ", max threads " << omp_get_max_threads() << "\n";
  return kExitOk;
}

CommandRegistrar reg{Command{"info", "show version, commit, compiler, dependencies and threads",
                             "usage: ridgedem info\n\nPrints the build facts.", 10, run_info}};

}  // namespace
}  // namespace ridgedem::cli
