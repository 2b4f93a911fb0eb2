#include "cli/args.hpp"

#include <cctype>

namespace ridgedem::cli {

Args::Args(const std::string& command, const std::vector<std::string>& argv, std::set<std::string> flags,
           std::set<std::string> valued, std::set<std::string> repeated)
    : command_(command) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    std::string a = argv[i];
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))) {
      std::string val;
      bool has_inline = false;
      if (auto eq = a.find('='); eq != std::string::npos && a.rfind("--", 0) == 0) {
        val = a.substr(eq + 1);
        a = a.substr(0, eq);
        has_inline = true;
      }
      if (flags.count(a)) {
        if (has_inline) throw UsageError(command_ + ": option " + a + " takes no value");
        flags_set_.insert(a);
      } else if (valued.count(a) || repeated.count(a)) {
        if (!has_inline) {
          if (i + 1 >= argv.size()) throw UsageError(command_ + ": option " + a + " needs a value");
          val = argv[++i];
        }
        auto& slot = values_[a];
        if (!repeated.count(a) && !slot.empty()) throw UsageError(command_ + ": option " + a + " given twice");
        slot.push_back(val);
      } else {
        throw UsageError(command_ + ": unknown option '" + a + "' (see ridgedem " + command_ + " --help)");
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> Args::values(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

void Args::expect_positional(std::size_t lo, std::size_t hi, const std::string& what) const {
  if (positional_.size() < lo) throw UsageError(command_ + ": missing " + what);
  if (positional_.size() > hi)
    throw UsageError(command_ + ": unexpected argument '" + positional_[hi] + "' (see ridgedem " + command_ + " --help)");
}

}  // namespace ridgedem::cli
