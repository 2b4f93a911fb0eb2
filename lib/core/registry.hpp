// ridgedem/core/registry.hpp — a name -> factory map, so that alternative models (beam damping, failure criteria,
// softening laws, contact force laws) are new files registered by key, never new branches of a switch on names.
// Keys are lower snake case and identical in code and case files. Not synchronised: register at start-up.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"

namespace ridgedem {

template <class Base, class... Args>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Base>(Args...)>;

  /// `kind` names what it holds in messages ("beam damping"); `key` is the case key the name comes from
  /// ("contact.law"), used as the InputError key of an unknown name (empty: `kind`).
  explicit Registry(std::string kind, std::string key = "") : kind_(std::move(kind)), key_(std::move(key)) {}

  /// Adds (or replaces) the factory for `name`.
  void add(const std::string& name, Factory f) { factories_[name] = std::move(f); }

  /// Builds the model registered as `name`; throws InputError naming the known names if it is unknown.
  std::unique_ptr<Base> create(const std::string& name, Args... args) const {
    auto it = factories_.find(name);
    if (it == factories_.end()) {
      std::string known;
      for (const auto& [k, f] : factories_) known += (known.empty() ? "" : ", ") + k;
      throw InputError(key_.empty() ? kind_ : key_, name, "unknown " + kind_ + "; known: " + known);
    }
    return it->second(std::forward<Args>(args)...);
  }

  /// The same with default-constructed arguments (e.g. an empty parameter map).
  std::unique_ptr<Base> create(const std::string& name) const
    requires(sizeof...(Args) > 0 && (std::is_default_constructible_v<std::decay_t<Args>> && ...))
  {
    return create(name, std::decay_t<Args>{}...);
  }

  bool contains(const std::string& name) const { return factories_.count(name) != 0; }

  /// Registered names, sorted.
  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const auto& [name, f] : factories_) k.push_back(name);
    return k;
  }

 private:
  std::string kind_, key_;
  std::map<std::string, Factory> factories_;
};

}  // namespace ridgedem
