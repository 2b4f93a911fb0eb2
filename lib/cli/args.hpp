// ridgedem/cli/args.hpp — a minimal, strict option parser: every option must be declared; anything else is
// a usage error with a one-line message.
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cli/command_registry.hpp"

namespace ridgedem::cli {

class Args {
 public:
  /// flags: options without a value (e.g. "--quiet"); valued: options taking one value (e.g. "--out");
  /// repeated: valued options that may appear several times (e.g. "--set").
  Args(const std::string& command, const std::vector<std::string>& argv, std::set<std::string> flags,
       std::set<std::string> valued, std::set<std::string> repeated = {});

  bool flag(const std::string& name) const { return flags_set_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  std::vector<std::string> values(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }
  /// Throws UsageError unless there are between lo and hi positional arguments.
  void expect_positional(std::size_t lo, std::size_t hi, const std::string& what) const;

 private:
  std::string command_;
  std::set<std::string> flags_set_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

}  // namespace ridgedem::cli
