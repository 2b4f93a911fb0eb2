// ridgedem/contact/force_law_registry.cpp — the name -> factory map of contact force laws.
// The built-in laws live in their own files (volume_potential_law.cpp, volume_linear_law.cpp) and expose a
// register function; they are listed once below so that the linker keeps their object files when this module
// is a static library (a static registrar object alone would be dropped). A new law is a new file plus one
// line in kBuiltins.
#include <map>
#include <mutex>

#include "contact/force_law.hpp"
#include "core/error.hpp"

namespace ridgedem::contact {

void register_volume_potential_law();
void register_volume_linear_law();

namespace {
using Builtin = void (*)();
constexpr Builtin kBuiltins[] = {&register_volume_potential_law, &register_volume_linear_law};

std::map<std::string, ForceLawFactory>& table() {
  static std::map<std::string, ForceLawFactory> t;
  return t;
}
std::mutex& table_mutex() {
  static std::mutex m;
  return m;
}
void ensure_builtins() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (Builtin b : kBuiltins) b();
  });
}
}  // namespace

void register_force_law(const std::string& name, ForceLawFactory factory) {
  std::lock_guard<std::mutex> lock(table_mutex());
  table()[name] = std::move(factory);
}

std::unique_ptr<ForceLaw> make_force_law(const ContactParams& params) {
  ensure_builtins();
  ForceLawFactory f;
  {
    std::lock_guard<std::mutex> lock(table_mutex());
    auto it = table().find(params.law);
    if (it != table().end()) f = it->second;
  }
  if (!f) {
    std::string known;
    for (const auto& n : force_law_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("contact.law", params.law, "unknown force law (known: " + known + ")");
  }
  return f(params);
}

std::vector<std::string> force_law_names() {
  ensure_builtins();
  std::lock_guard<std::mutex> lock(table_mutex());
  std::vector<std::string> names;
  for (const auto& [n, f] : table()) names.push_back(n);
  return names;
}

}  // namespace ridgedem::contact
