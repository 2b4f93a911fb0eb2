// verification/layout/layout_rules.hpp — the two rules of the `layout` rung as pure functions of a file's
// repository-relative path and text: (1) nothing refers outside the repository, (2) lib/ includes point down
// the layer order of the README. The walk over the tree is in test_layout.cpp; these are tested on synthetic
// inputs there too.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ridgedem::layout {

/// One broken rule: the file (repository-relative, '/' separated), the 1-based line, and why.
struct Finding {
  std::string file;
  int line = 0;
  std::string reason;
};

/// Whether the walk reads this file: sources, scripts, cases, CMake files and docs (by name and extension;
/// extensionless files under scripts/ and .ci/). Data (csv, dat, obj, png, pdf, result json) is not read, and
/// neither is a file whose first line is the provenance header `# ridgedem analyze (` that `ridgedem analyze`
/// writes into its outputs (its command line records where the runs were, which is provenance, not a read).
bool is_scanned(std::string_view rel_path, std::string_view first_line);

/// Rule 1: references outside the repository — `../shared`, the absolute machine paths `/work/`, `/root/`,
/// `/home/`, and any relative path with `..` that, taken from the file's folder, leaves the repository.
std::vector<Finding> outside_references(std::string_view rel_path, std::string_view text);

/// Layer index of a lib/ folder in core ← geometry ← {bonds, contact, hydro} ← integrate ← scene ← io ← run ←
/// cli (siblings share an index); nullopt for analysis (it has its own list) and for unknown folders.
std::optional<int> layer_index(std::string_view module);

/// Whether lib/<from>/ may include a header of lib/<to>/.
bool may_include(std::string_view from, std::string_view to);

/// Rule 2: every `#include "X/..."` (or `#include "../X/..."`) in lib/Y/ must satisfy may_include(Y, X); a
/// lib/ folder the rule does not know is itself a finding (add it to the order here and in the README).
std::vector<Finding> layer_violations(std::string_view rel_path, std::string_view text);

/// The version in `project(<name> VERSION x.y.z ...)` of a CMakeLists.txt text, or "" when there is none.
std::string cmake_project_version(std::string_view cmakelists);

/// The top-level `version:` of a CITATION.cff text (quotes stripped), or "" when there is none.
std::string cff_version(std::string_view cff);

}  // namespace ridgedem::layout
