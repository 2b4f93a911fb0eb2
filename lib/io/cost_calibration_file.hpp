// ridgedem/io/cost_calibration_file.hpp — the per-machine cost coefficients of `ridgedem info`'s wall-time
// prediction (run/cost_model.hpp) as a small TOML file: one [[calibration]] table per (machine, thread count),
// written by `ridgedem bench --calibrate`. Default place: $XDG_CACHE_HOME/ridgedem/cost.toml, else
// ~/.cache/ridgedem/cost.toml. A table names its machine, threads, UTC date and the commit that measured it, and
// the four coefficients in µs of wall time per step:
//   intact_us (a, per intact floe particle), rubble_us (b, per floe particle that lost a beam, or a loose body),
//   contact_us (c, per force-carrying contact), kinematic_us (d, per kinematic or fixed body), and midpoint_us (e,
//   per intact or rubble particle, added for runs with run.damping_velocity = "midpoint": the damping solve of
//   lib/MODEL.md §6.5), and step_us (s, per step whatever the size: starting the threads of every parallel loop,
//   the serial sums); e and s are optional on reading, 0 in files of builds before them.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace ridgedem::io {

struct CostCalibration {
  std::string machine;       ///< host name
  int threads = 1;           ///< OpenMP threads the coefficients were timed with
  std::string date;          ///< UTC, ISO 8601
  std::string commit;        ///< build that measured them
  double intact_us = 0.0;    ///< a [µs per particle-step]
  double rubble_us = 0.0;    ///< b [µs per particle-step]
  double contact_us = 0.0;   ///< c [µs per contact-step]
  double kinematic_us = 0.0; ///< d [µs per particle-step]
  double midpoint_us = 0.0;  ///< e [µs per intact or rubble particle-step] with mid-step damping
  double step_us = 0.0;      ///< s [µs per step], independent of the scene's size
  double seconds = 0.0;      ///< wall time the calibration took [s]
};

/// $XDG_CACHE_HOME/ridgedem/cost.toml, else $HOME/.cache/ridgedem/cost.toml; "" if neither variable is set.
std::string default_cost_calibration_path();

/// Every table of the file; an absent file is an empty list. Throws InputError naming the file and the key
/// ("calibration[2].contact_us") for a syntax error, a missing key, a wrong type or a negative/non-finite coefficient.
std::vector<CostCalibration> read_cost_calibrations(const std::string& path);

/// The entry for (machine, threads) in the file, if any (the last one if repeated).
std::optional<CostCalibration> find_cost_calibration(const std::string& path, const std::string& machine, int threads);

/// Writes `c` into the file, replacing the entry of the same machine and thread count and keeping the others;
/// creates the folder. Atomic (temporary name, then rename). Throws Error if the file cannot be written.
void store_cost_calibration(const std::string& path, const CostCalibration& c);

/// The host name of this machine (gethostname), "unknown" if none.
std::string machine_name();

/// CPU time of the whole machine since boot [s]: busy (user, nice, system, irq, softirq, steal) and in all (busy,
/// idle, iowait), summed over its cores (Linux /proc/stat); {0, 0} where it cannot be read.
struct MachineCpu {
  double busy = 0.0, total = 0.0;
};
MachineCpu machine_cpu();

/// CPU time of this process so far, all its threads, user + system [s] (getrusage).
double process_cpu_seconds();

}  // namespace ridgedem::io
