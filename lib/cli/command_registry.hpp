// ridgedem/cli/command_registry.hpp — subcommands register themselves by name (one file per subcommand).
// The cli/ sources are compiled straight into the executable, so the static registrars are never dropped.
#pragma once
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace ridgedem::cli {

/// Exit codes: 0 success, 1 runtime failure (bad case, instability), 2 usage error.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

/// Thrown for a usage error (unknown option, missing argument); main prints one line and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Command {
  std::string name;
  std::string summary;  ///< one line for `ridgedem --help`
  std::string usage;    ///< full help for `ridgedem <name> --help`
  int order = 100;      ///< position in the help listing
  std::function<int(const std::vector<std::string>& args)> run;
};

std::map<std::string, Command>& registry();

struct CommandRegistrar {
  explicit CommandRegistrar(Command c) { registry()[c.name] = std::move(c); }
};

}  // namespace ridgedem::cli
