// verification/layout/layout_rules.cpp — the `layout` rung's rules (see layout_rules.hpp).
#include "layout_rules.hpp"

#include <array>
#include <cctype>
#include <filesystem>
#include <regex>
#include <sstream>

namespace ridgedem::layout {
namespace {

namespace fs = std::filesystem;

std::string_view extension(std::string_view name) {
  const auto dot = name.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : name.substr(dot);
}

std::string_view file_name(std::string_view rel_path) {
  const auto slash = rel_path.rfind('/');
  return slash == std::string_view::npos ? rel_path : rel_path.substr(slash + 1);
}

std::string folder_of(std::string_view rel_path) {
  const auto slash = rel_path.rfind('/');
  return slash == std::string_view::npos ? std::string{} : std::string(rel_path.substr(0, slash));
}

// Calls f(line_number, line) for every line of text.
template <class F>
void for_each_line(std::string_view text, F&& f) {
  int n = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto end = text.find('\n', pos);
    const auto stop = end == std::string_view::npos ? text.size() : end;
    f(++n, text.substr(pos, stop - pos));
    if (end == std::string_view::npos) break;
    pos = end + 1;
  }
}

// True when folder/rel, normalised lexically, climbs above the repository root.
bool leaves_repository(const std::string& folder, std::string_view rel) {
  const fs::path p = (fs::path(folder.empty() ? "." : folder) / fs::path(std::string(rel))).lexically_normal();
  return !p.empty() && *p.begin() == "..";
}

// The lib/ module a repository path lies in ("lib/geometry/cgal/x.cpp" -> "geometry"), or "" outside lib/.
std::string module_of(const fs::path& p) {
  auto it = p.begin();
  if (it == p.end() || *it != "lib") return {};
  if (++it == p.end()) return {};
  auto next = it;
  if (++next == p.end()) return {};  // a file directly in lib/ (CMakeLists.txt, MODEL.md) is in no module
  return it->string();
}

}  // namespace

bool is_scanned(std::string_view rel_path, std::string_view first_line) {
  if (first_line.starts_with("# ridgedem analyze (")) return false;
  const auto name = file_name(rel_path);
  if (name == "CMakeLists.txt" || name == "CMakePresets.json" || name == "Snakefile" || name == "LICENSE") return true;
  static constexpr std::array<std::string_view, 14> kText = {".cpp", ".hpp", ".h",   ".in",  ".cmake", ".toml", ".md",
                                                             ".gp",  ".sh",  ".py",  ".cff", ".yaml",  ".yml",  ".smk"};
  const auto ext = extension(name);
  for (auto e : kText)
    if (ext == e) return true;
  const bool script_folder = rel_path.starts_with("scripts/") || rel_path.starts_with(".ci/") ||
                             rel_path.find("/scripts/") != std::string_view::npos;
  return ext.empty() && script_folder;
}

std::vector<Finding> outside_references(std::string_view rel_path, std::string_view text) {
  std::vector<Finding> out;
  const std::string folder = folder_of(rel_path);
  // A run of "../" (at least one) and what follows up to a delimiter: the path a reader would follow.
  static const std::regex kParent(R"((?:\.\./)+[^\s"'`()<>\[\]{},;:]*)");
  static constexpr std::array<std::string_view, 4> kForbidden = {"../shared", "/work/", "/root/", "/home/"};
  for_each_line(text, [&](int n, std::string_view line) {
    for (auto f : kForbidden)
      if (line.find(f) != std::string_view::npos)
        out.push_back({std::string(rel_path), n, "refers to '" + std::string(f) + "' outside the repository"});
    const std::string s(line);
    for (std::sregex_iterator it(s.begin(), s.end(), kParent), end; it != end; ++it) {
      // Only a path that starts the token: "a/../b" goes up inside its own prefix, not from the file's folder.
      const auto at = static_cast<std::size_t>(it->position());
      if (at > 0 && (std::isalnum(static_cast<unsigned char>(s[at - 1])) || s[at - 1] == '_' || s[at - 1] == '.' ||
                     s[at - 1] == '/' || s[at - 1] == '-'))
        continue;
      if (leaves_repository(folder, it->str()))
        out.push_back({std::string(rel_path), n, "relative path '" + it->str() + "' leaves the repository"});
    }
  });
  return out;
}

std::optional<int> layer_index(std::string_view module) {
  // The README's order: core ← geometry ← {bonds, contact, hydro} ← integrate ← scene ← io ← run ← cli.
  static constexpr std::array<std::pair<std::string_view, int>, 10> kLayers = {{{"core", 0},
                                                                                {"geometry", 1},
                                                                                {"bonds", 2},
                                                                                {"contact", 2},
                                                                                {"hydro", 2},
                                                                                {"integrate", 3},
                                                                                {"scene", 4},
                                                                                {"io", 5},
                                                                                {"run", 6},
                                                                                {"cli", 7}}};
  for (const auto& [name, index] : kLayers)
    if (name == module) return index;
  return std::nullopt;
}

bool may_include(std::string_view from, std::string_view to) {
  if (from == to) return true;
  // analysis reads results beside run: core, geometry, scene and io; only cli reads analysis.
  if (from == "analysis") return to == "core" || to == "geometry" || to == "scene" || to == "io";
  if (to == "analysis") return from == "cli";
  const auto f = layer_index(from), t = layer_index(to);
  return f && t && *t < *f;  // strictly below: siblings (bonds, contact, hydro) do not include each other
}

std::vector<Finding> layer_violations(std::string_view rel_path, std::string_view text) {
  std::vector<Finding> out;
  const fs::path file(std::string{rel_path});
  const std::string from = module_of(file);
  if (from.empty()) return out;
  if (from != "analysis" && !layer_index(from)) {
    out.push_back({std::string(rel_path), 1, "lib/" + from + "/ is not in the layer order of the layout rung"});
    return out;
  }
  static const std::regex kInclude(R"(^\s*#\s*include\s*"([^"]+)\")");
  for_each_line(text, [&](int n, std::string_view line) {
    std::match_results<std::string_view::const_iterator> m;
    if (!std::regex_search(line.begin(), line.end(), m, kInclude)) return;
    const std::string inc = m[1].str();
    fs::path target;
    if (inc.starts_with("./") || inc.starts_with("../"))
      target = (file.parent_path() / inc).lexically_normal();
    else if (inc.find('/') != std::string::npos)
      target = fs::path("lib") / inc;
    else
      return;  // a header of the same folder
    const std::string to = module_of(target);
    if (to.empty()) {
      out.push_back({std::string(rel_path), n, "includes \"" + inc + "\", which is not a lib/ module header"});
    } else if (!may_include(from, to)) {
      out.push_back({std::string(rel_path), n,
                     "lib/" + from + "/ includes \"" + inc + "\" from lib/" + to + "/, up the layer order"});
    }
  });
  return out;
}

std::string cmake_project_version(std::string_view cmakelists) {
  static const std::regex kProject(R"(project\s*\(\s*[A-Za-z0-9_]+[^)]*\bVERSION\s+([0-9][0-9A-Za-z.]*))");
  const std::string s(cmakelists);
  std::smatch m;
  return std::regex_search(s, m, kProject) ? m[1].str() : std::string{};
}

std::string cff_version(std::string_view cff) {
  std::string out;
  for_each_line(cff, [&](int, std::string_view line) {
    if (!out.empty() || !line.starts_with("version:")) return;  // top level only: nested keys are indented
    std::string v(line.substr(8));
    const auto b = v.find_first_not_of(" \t\"'"), e = v.find_last_not_of(" \t\"'\r");
    out = b == std::string::npos ? std::string{} : v.substr(b, e - b + 1);
  });
  return out;
}

}  // namespace ridgedem::layout
