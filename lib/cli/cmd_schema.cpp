// `ridgedem schema` — the case-file schema: every key with type, default, range, unit and dimension.
#include <iostream>

#include "cli/args.hpp"
#include "scene/case_schema.hpp"

namespace ridgedem::cli {
namespace {

int run_schema(const std::vector<std::string>& argv) {
  Args args("schema", argv, {"--markdown"}, {});
  args.expect_positional(0, 0, "");
  const auto& s = scene::case_schema();
  if (args.flag("--markdown")) {
    std::cout << s.markdown();
    return kExitOk;
  }
  for (const auto& k : s.keys()) {
    std::cout << k.path() << "  (" << scene::type_name(k.type) << ")  ";
    if (!std::holds_alternative<std::monostate>(k.default_value))
      std::cout << "default " << scene::format_value(k.default_value);
    else
      std::cout << (k.required ? "required" : "optional");
    std::cout << "  [" << (k.unit.empty() ? "-" : k.unit) << "]  dim " << scene::format_dim(k.dim) << "\n";
  }
  return kExitOk;
}

CommandRegistrar reg{Command{"schema", "list every case-file key (type, default, range, unit, dimension)",
                             "usage: ridgedem schema [--markdown]\n\nPrints the case schema; --markdown prints "
                             "the tables of cases/README.md.",
                             40, run_schema}};

}  // namespace
}  // namespace ridgedem::cli
