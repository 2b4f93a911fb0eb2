// ridgedem — command-line entry point. Thin: parses, dispatches to a registered subcommand, reports errors.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command_registry.hpp"
#include "core/build_info.hpp"
#include "core/error.hpp"

namespace ridgedem::cli {

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> r;
  return r;
}

namespace {
void print_help() {
  std::cout << "ridgedem " << build_info::version()
            << " — 3D FEM-DEM simulator of sea-ice pressure ridge formation\n\n"
               "usage: ridgedem <command> [options]\n       ridgedem --version | --help\n\ncommands:\n";
  std::vector<const Command*> cmds;
  for (const auto& [name, c] : registry()) cmds.push_back(&c);
  std::sort(cmds.begin(), cmds.end(), [](auto* a, auto* b) { return a->order < b->order || (a->order == b->order && a->name < b->name); });
  for (const Command* c : cmds) {
    std::string pad(c->name.size() < 10 ? 10 - c->name.size() : 1, ' ');
    std::cout << "  " << c->name << pad << c->summary << "\n";
  }
  std::cout << "\n'ridgedem <command> --help' describes each command.\n";
}
}  // namespace

}  // namespace ridgedem::cli

int main(int argc, char** argv) {
  using namespace ridgedem::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << "ridgedem: missing command (see ridgedem --help)\n";
    return kExitUsage;
  }
  const std::string& first = args[0];
  if (first == "--help" || first == "-h" || first == "help") {
    print_help();
    return kExitOk;
  }
  if (first == "--version" || first == "-V") {
    std::cout << "ridgedem " << ridgedem::build_info::version() << " (" << ridgedem::build_info::commit() << ")\n";
    return kExitOk;
  }
  auto it = registry().find(first);
  if (it == registry().end()) {
    if (!first.empty() && first[0] == '-')
      std::cerr << "ridgedem: unknown option '" << first << "' (see ridgedem --help)\n";
    else
      std::cerr << "ridgedem: unknown command '" << first << "' (see ridgedem --help)\n";
    return kExitUsage;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
    std::cout << it->second.usage << "\n";
    return kExitOk;
  }
  try {
    return it->second.run(rest);
  } catch (const UsageError& e) {
    std::cerr << "ridgedem " << e.what() << "\n";
    return kExitUsage;
  } catch (const ridgedem::Error& e) {
    std::cerr << "ridgedem " << first << ": error: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "ridgedem " << first << ": internal error: " << e.what() << "\n";
    return kExitFailure;
  }
}
