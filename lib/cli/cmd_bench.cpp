// `ridgedem bench --calibrate` — times the cost calibration's built-in scenes on this machine
// (run/cost_calibration.hpp) and stores the per-kind coefficients for `ridgedem info` in the calibration file
// (io/cost_calibration_file.hpp).
#include <omp.h>

#include <iomanip>
#include <iostream>

#include "cli/args.hpp"
#include "io/cost_calibration_file.hpp"
#include "run/cost_calibration.hpp"
#include "run/run_setup.hpp"

namespace ridgedem::cli {
namespace {

double parse_positive(const std::string& opt, const std::string& s) {
  try {
    std::size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos == s.size() && v > 0.0 && v < 1e6) return v;
  } catch (const std::exception&) {
  }
  throw UsageError("bench: option " + opt + " needs a positive number, got '" + s + "'");
}

int run_bench(const std::vector<std::string>& argv) {
  Args args("bench", argv, {"--calibrate", "--dry-run", "--force"}, {"--seconds", "--threads", "--file", "--rubble-state"});
  args.expect_positional(0, 0, "");
  if (!args.flag("--calibrate")) throw UsageError("bench: nothing to do (give --calibrate)");
  const double seconds = args.value("--seconds") ? parse_positive("--seconds", *args.value("--seconds")) : 3.0;
  std::vector<std::string> warnings;
  if (auto t = args.value("--threads")) {
    std::int64_t n = 0;
    try {
      std::size_t pos = 0;
      n = std::stoll(*t, &pos);
      if (pos != t->size()) n = -1;
    } catch (const std::exception&) {
      n = -1;
    }
    if (n < 0) throw UsageError("bench: option --threads needs an integer >= 0, got '" + *t + "'");
    run::apply_threads(n, "--threads", warnings);
  }
  const std::string file = args.value("--file").value_or(io::default_cost_calibration_path());
  for (const auto& w : warnings) std::cerr << "ridgedem bench: warning: " << w << "\n";

  const run::Calibration cal = run::calibrate_cost(seconds, args.value("--rubble-state").value_or(""));
  const io::CostCalibration& c = cal.coefficients;
  std::cout << std::setprecision(4) << "cost calibration on " << c.machine << ", " << c.threads << " threads, "
            << c.date << " (" << c.seconds << " s)\n";
  std::cout << "  scene       steps   intact   rubble  contacts  kinematic   µs/step  beams µs  contact µs\n";
  for (const auto& s : cal.scenes)
    std::cout << "  " << std::left << std::setw(10) << s.name << std::right << std::setw(7) << s.steps << std::setw(9)
              << s.counts.intact << std::setw(9) << s.counts.rubble << std::setw(10) << s.counts.contacts
              << std::setw(11) << s.counts.kinematic << std::setw(10) << s.step_us << std::setw(10) << s.beams_us
              << std::setw(12) << s.contact_us << "\n";
  std::cout << "coefficients [µs per step]: intact a = " << c.intact_us << ", rubble b = " << c.rubble_us
            << ", contact c = " << c.contact_us << ", kinematic d = " << c.kinematic_us
            << ", mid-step damping e = " << c.midpoint_us << ", per step s = " << c.step_us << "\n";
  for (const auto& w : cal.warnings) std::cerr << "ridgedem bench: warning: " << w << "\n";
  std::cout << "other processes used " << std::setprecision(2) << 100.0 * cal.others_share
            << " % of the machine's CPU time meanwhile\n";
  if (args.flag("--dry-run")) return kExitOk;
  if (cal.loaded() && !args.flag("--force")) {
    std::cerr << "ridgedem bench: the machine was loaded (other processes used more than "
              << 100.0 * run::loaded_share() << " % of its CPU time): not written to " << file
              << " (the coefficients would be a loaded machine's); rerun with the cores free, or store them with "
                 "--force\n";
    return kExitFailure;  // the store asked for did not happen: a script must not read on as if it had
  }
  io::store_cost_calibration(file, c);
  std::cout << "written to " << file << "\n";
  return kExitOk;
}

CommandRegistrar reg{Command{
    "bench", "calibrate the per-kind step costs that `info` predicts wall time from",
    "usage: ridgedem bench --calibrate [--seconds S] [--threads N] [--file FILE] [--rubble-state CP.h5]\n"
    "                      [--dry-run] [--force]\n\n"
    "Times three built-in scenes (cases/calibration/: a kinematic floe, a floating intact floe, a rubble pile)\n"
    "for about S wall seconds each (default 3) with N OpenMP threads (default: all cores; 0 = all cores) and\n"
    "derives the wall µs per step of an intact particle (a), a rubble particle (b), a contact (c) and a\n"
    "kinematic particle (d) (cases/README.md, \"Cost of a run\"). Stores them with this machine's name, the\n"
    "thread count, the date and the commit in FILE (default $XDG_CACHE_HOME/ridgedem/cost.toml, else\n"
    "~/.cache/ridgedem/cost.toml), replacing an entry of the same machine and thread count; `ridgedem info`\n"
    "reads it. Each time is the fastest of many short blocks: the figures are for a machine with the cores\n"
    "to itself; a calibration during which other processes used more than 25 % of the machine's CPU time\n"
    "(Linux /proc/stat; RIDGEDEM_CALIBRATION_MAX_LOAD sets the share) is not stored unless --force (exit 1).\n\n"
    "  --rubble-state CP.h5  time this checkpoint (e.g. bench/data/rubble-state.h5, a ridge in its second\n"
    "                        phase) instead of the built-in rubble pile: a real keel's contacts cost more\n"
    "  --dry-run             time and print, write nothing\n"
    "  --force               store the coefficients even if the machine was loaded",
    60, run_bench}};

}  // namespace
}  // namespace ridgedem::cli
