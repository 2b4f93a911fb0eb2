// Rung `layout` — the repository stands on its own and its imports point one way.
//
// Claims: (1) no source, script, case, CMake file or document of the repository refers outside it (`../shared`,
// the machine paths `/work/`, `/root/`, `/home/`, or a relative path that climbs above the root), so a plain
// clone with nothing beside it builds and passes; (2) every `#include "X/..."` in lib/Y/ points down the layer
// order of the README, core ← geometry ← {bonds, contact, hydro} ← integrate ← scene ← io ← run ← cli, with
// analysis reading core, geometry, scene and io and read only by cli. Reference: README.md (Layout).
// Both rules are first shown to fire on synthetic files that break them, so the walk over the real tree
// cannot pass vacuously. Exact (string matching); no tolerance.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "layout_rules.hpp"

using namespace ridgedem::layout;
namespace fs = std::filesystem;

TEST_CASE("the outside-reference rule fires on every kind of outside path", "[layout]") {
  CHECK(outside_references("README.md", "see `../shared/design/MODEL.md`").size() == 2);  // the name and the climb
  CHECK(outside_references("lib/x/y.cpp", "// ../shared/z").size() == 1);  // lib/shared is inside, the name is not
  CHECK(outside_references("bench/x.cpp", "// /work/shared/bench/README.md").size() == 1);
  CHECK(outside_references("cases/a/case.toml", "mesh = \"/home/me/box.obj\"").size() == 1);
  CHECK(outside_references("scripts/run", "cp /root/x .").size() == 1);
  // A parent path taken from the file's folder: two levels up from cases/a/ is the root, three is outside.
  CHECK(outside_references("cases/a/README.md", "[S1](../../lab/S1/)").empty());
  CHECK(outside_references("cases/a/README.md", "[x](../../../other/x.md)").size() == 1);
  CHECK(outside_references("CMakeLists.txt", "include(../elsewhere/x.cmake)").size() == 1);
  CHECK(outside_references("scripts/figures", "cd \"$(dirname \"$0\")/../paper\"").empty());
  // "a/../b" climbs inside its own prefix, not from the file's folder.
  CHECK(outside_references("README.md", "build/../lib").empty());
  const auto f = outside_references("scripts/x", "a\nb\ncat /work/y\n");
  REQUIRE(f.size() == 1);
  CHECK(f[0].line == 3);
  CHECK(f[0].file == "scripts/x");
}

TEST_CASE("the walk reads sources, scripts, cases, CMake and docs, not data or tool-written outputs", "[layout]") {
  for (const char* p : {"lib/core/types.hpp", "lib/io/x.cpp", "CMakeLists.txt", "cmake/RidgedemHelpers.cmake",
                        "cases/demo/case.toml", "README.md", "paper/fig3.gp", "scripts/ladder", ".ci/run",
                        "verification/cli/cli_usage.sh", "CMakePresets.json", "CITATION.cff", "lib/core/build_info.cpp.in"})
    CHECK(is_scanned(p, "// header"));
  for (const char* p : {"paper/data/x.csv", "bench/data/voronoi-box-512.obj", "paper/fig3.png", "paper/data/summary.json",
                        "validation/lab-S1/F_delta.csv", "lib/noext"})
    CHECK_FALSE(is_scanned(p, "// header"));
  CHECK_FALSE(is_scanned("paper/data/mini/h0.05/phase.gp", "# ridgedem analyze (ridgedem 0.1.0, commit 5b448de3fe0e): ..."));
}

TEST_CASE("the layer order: down is allowed, up and sideways are not", "[layout]") {
  CHECK(may_include("geometry", "core"));
  CHECK(may_include("integrate", "hydro"));
  CHECK(may_include("cli", "analysis"));
  CHECK(may_include("cli", "run"));
  CHECK(may_include("run", "io"));
  CHECK(may_include("analysis", "io"));
  CHECK(may_include("analysis", "scene"));
  CHECK(may_include("contact", "contact"));
  CHECK_FALSE(may_include("core", "geometry"));
  CHECK_FALSE(may_include("bonds", "contact"));  // siblings
  CHECK_FALSE(may_include("scene", "io"));
  CHECK_FALSE(may_include("io", "run"));
  CHECK_FALSE(may_include("io", "analysis"));
  CHECK_FALSE(may_include("scene", "analysis"));
  CHECK_FALSE(may_include("analysis", "cli"));
  CHECK_FALSE(may_include("analysis", "integrate"));
  CHECK_FALSE(layer_index("analysis"));
  CHECK_FALSE(layer_index("postprocess"));
}

TEST_CASE("the include rule fires on an include up the order, through ../ too, and on an unknown module", "[layout]") {
  const std::string ok = "#include <vector>\n#include \"core/types.hpp\"\n#include \"overlap.hpp\"\n";
  CHECK(layer_violations("lib/geometry/overlap.cpp", ok).empty());
  CHECK(layer_violations("lib/geometry/cgal/hull.cpp", ok).empty());  // a subfolder belongs to its module
  const auto up = layer_violations("lib/geometry/overlap.cpp", ok + "  #  include \"integrate/simulation.hpp\"\n");
  REQUIRE(up.size() == 1);
  CHECK(up[0].line == 4);
  CHECK(layer_violations("lib/contact/pair_force.cpp", "#include \"../hydro/drag.hpp\"\n").size() == 1);
  CHECK(layer_violations("lib/contact/pair_force.cpp", "#include \"../../verification/x.hpp\"\n").size() == 1);
  CHECK(layer_violations("lib/scene/x.cpp", "#include \"analysis/phases.hpp\"\n").size() == 1);
  CHECK(layer_violations("lib/postprocess/x.cpp", "#include \"core/types.hpp\"\n").size() == 1);
  // Files outside lib/ may include anything.
  CHECK(layer_violations("verification/x/test.cpp", "#include \"cli/args.hpp\"\n").empty());
}

TEST_CASE("CITATION.cff names the version of CMakeLists.txt", "[layout]") {
  CHECK(cmake_project_version("cmake_minimum_required(VERSION 3.25)\nproject(ridgedem VERSION 0.1.0 LANGUAGES C CXX)") ==
        "0.1.0");
  CHECK(cmake_project_version("project(x LANGUAGES CXX)").empty());
  CHECK(cff_version("cff-version: 1.2.0\nversion: \"0.2.1\"\nreferences:\n  - version: 9\n") == "0.2.1");
  CHECK(cff_version("cff-version: 1.2.0\n").empty());
  const fs::path root(RIDGEDEM_SOURCE_DIR);
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string want = cmake_project_version(slurp(root / "CMakeLists.txt"));
  REQUIRE_FALSE(want.empty());
  CHECK(cff_version(slurp(root / "CITATION.cff")) == want);
}

namespace {

// Every file of the repository the walk reads, as (relative path, text); build output and git data skipped.
std::vector<std::pair<std::string, std::string>> repository_files() {
  const fs::path root(RIDGEDEM_SOURCE_DIR);
  std::vector<std::pair<std::string, std::string>> files;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const auto name = it->path().filename().string();
    const auto rel = it->path().lexically_relative(root).generic_string();
    if (it->is_directory() && (name == ".git" || rel == "build" || rel == "out")) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || name == ".git") continue;  // a worktree's .git is a file naming its git dir
    std::ifstream in(it->path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const std::string first = text.substr(0, text.find('\n'));
    if (is_scanned(rel, first)) files.emplace_back(rel, std::move(text));
  }
  return files;
}

std::string report(const std::vector<Finding>& f) {
  std::string s;
  for (const auto& x : f) s += x.file + ":" + std::to_string(x.line) + ": " + x.reason + "\n";
  return s;
}

}  // namespace

TEST_CASE("the repository refers to nothing outside it and its includes point down the layers", "[layout]") {
  const auto files = repository_files();
  // The walk must see the tree (a wrong root would pass vacuously): the README, a case and lib/ headers.
  std::size_t lib_files = 0;
  bool readme = false, case_file = false;
  for (const auto& [p, t] : files) {
    lib_files += p.starts_with("lib/");
    readme |= p == "README.md";
    case_file |= p.starts_with("cases/") && p.ends_with("case.toml");
  }
  REQUIRE(readme);
  REQUIRE(case_file);
  REQUIRE(lib_files > 100);
  std::vector<Finding> outside, layers;
  for (const auto& [p, t] : files) {
    // This rung's own folder spells out the patterns it looks for (rules, synthetic inputs, comments).
    if (!p.starts_with("verification/layout/"))
      for (auto& f : outside_references(p, t)) outside.push_back(std::move(f));
    for (auto& f : layer_violations(p, t)) layers.push_back(std::move(f));
  }
  INFO(report(outside));
  CHECK(outside.empty());
  INFO(report(layers));
  CHECK(layers.empty());
}
