// ridgedem/contact/force_law_registry.cpp — the contact force laws by name (core/registry.hpp). The built-in laws
// live in their own files and are listed once in kBuiltins, so that the linker keeps their object files.
#include "contact/force_law.hpp"
#include "core/registry.hpp"

namespace ridgedem::contact {

void register_volume_potential_law();
void register_volume_linear_law();

namespace {
using Builtin = void (*)();
constexpr Builtin kBuiltins[] = {&register_volume_potential_law, &register_volume_linear_law};

Registry<ForceLaw, const ContactParams&>& table() {
  static Registry<ForceLaw, const ContactParams&> t("force law", "contact.law");
  return t;
}

/// The table with the built-in laws registered (once, the first time it is used).
Registry<ForceLaw, const ContactParams&>& laws() {
  static const bool once = [] {
    for (Builtin b : kBuiltins) b();
    return true;
  }();
  (void)once;
  return table();
}
}  // namespace

void register_force_law(const std::string& name, ForceLawFactory factory) { table().add(name, std::move(factory)); }

std::unique_ptr<ForceLaw> make_force_law(const ContactParams& params) { return laws().create(params.law, params); }

std::vector<std::string> force_law_names() { return laws().keys(); }

}  // namespace ridgedem::contact
