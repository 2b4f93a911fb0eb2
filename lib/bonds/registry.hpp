// ridgedem/bonds/registry.hpp — the beam-model registries (core/registry.hpp) and their parameter maps. Each model
// file defines one `register_<key>(Registry<Base>&)` that builtin_models.cpp calls once (a static library would
// drop self-registering objects nobody references).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/registry.hpp"

namespace ridgedem::bonds {

/// Named scalar parameters of a model ("zeta" -> 0.75). Unknown keys are rejected by each factory.
using ParameterMap = std::map<std::string, double>;

/// The beam-model registries: ridgedem::Registry (core/registry.hpp) with the models' parameter map.
template <class Base>
using Registry = ridgedem::Registry<Base, const ParameterMap&>;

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
