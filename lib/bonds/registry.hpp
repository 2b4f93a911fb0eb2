// ridgedem/bonds/registry.hpp — a name -> factory map, so that alternative models (damping, failure criteria,
// softening laws) are added as new files that register themselves, never as new branches of a switch on names.
//
// Static libraries drop object files nobody references, so self-registering static objects would silently
// vanish from ridgedem_bonds. Instead each model file defines one `register_<key>(Registry<Base>&)` function and
// builtin_models.cpp calls them once, the first time a registry is used (one line per model file).
// Keys are lower snake case and identical in code and case files (style.md).
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace ridgedem::bonds {

/// Named scalar parameters of a model ("zeta" -> 0.75). Unknown keys are rejected by each factory.
using ParameterMap = std::map<std::string, double>;

template <class Base>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Base>(const ParameterMap&)>;

  /// Adds (or replaces) the factory for `key`.
  void add(const std::string& key, Factory f) { factories_[key] = std::move(f); }

  /// Builds the model registered as `key`; throws InputError naming the known keys if it is unknown.
  std::unique_ptr<Base> create(const std::string& key, const ParameterMap& params = {}) const {
    auto it = factories_.find(key);
    if (it == factories_.end()) {
      std::string known;
      for (const auto& [k, f] : factories_) known += (known.empty() ? "" : ", ") + k;
      throw InputError(kind_, key, "unknown model; known: " + known);
    }
    return it->second(params);
  }

  bool contains(const std::string& key) const { return factories_.count(key) != 0; }

  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const auto& [name, f] : factories_) k.push_back(name);
    return k;
  }

  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

 private:
  std::string kind_;  ///< what the registry holds, for error messages ("beam damping")
  std::map<std::string, Factory> factories_;
};

/// Reads parameter `key` from `p` (or `fallback`), and rejects keys not listed in `allowed`.
inline double parameter(const ParameterMap& p, const std::string& key, double fallback) {
  auto it = p.find(key);
  return it == p.end() ? fallback : it->second;
}
inline void check_parameters(const ParameterMap& p, const std::vector<std::string>& allowed,
                             const std::string& model) {
  for (const auto& [k, v] : p) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == k;
    if (!ok) throw InputError(model + "." + k, std::to_string(v), "unknown parameter of this model");
  }
}

}  // namespace ridgedem::bonds
