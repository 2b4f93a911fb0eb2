// ridgedem/run/run_case.hpp — runs a case end to end: case (or checkpoint) → scene → Simulation → observers →
// result file. `ridgedem run` is a thin wrapper around it.
//
// Order of work: the case is read, validated and built, the paths are checked and the Simulation is constructed
// (which refuses an unstable dt) BEFORE any file is created, so a refused run writes nothing. Results are kept
// in memory (io/run_record.hpp) and written in one go when the run completes.
// A run stops early — writing a checkpoint that alone continues it (`--resume`, any folder, any machine with
// the same build) — when its wall budget is spent, on SIGINT/SIGTERM (stop_flag) or at the test hook: status
// unfinished. An InstabilityError writes the last good state to "<checkpoint>.unstable.h5" (the last regular
// checkpoint is kept): status unstable. Continuing with the same build and thread count is bit for bit: the
// result of a run in any number of chunks equals the uninterrupted one except for /meta wall_time_s.
#pragma once
#include <csignal>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "integrate/system.hpp"
#include "run/observer.hpp"

namespace ridgedem::run {

struct RunOptions {
  std::string case_path;               ///< case file; may be empty when resuming (the checkpoint holds the case)
  std::vector<std::string> overrides;  ///< "section.key=value"; on resume only the keys of `ridgedem run --help` (run.duration, run.threads, run.dt, ...)
  std::string out_path;                ///< RESULT.h5; on resume "" = the checkpoint's result name beside the checkpoint
  std::string resume_path;             ///< checkpoint to continue from ("" = fresh run)
  std::string checkpoint_path;         ///< "" = output.checkpoint_file, the resumed file, or RESULT.checkpoint.h5
  std::int64_t threads = -1;           ///< >= 0 overrides run.threads (same rule: 0 = all cores); -1 = the case's
  double wall_budget_s = 0.0;          ///< > 0: stop with a checkpoint after this many wall seconds
  std::int64_t interrupt_after_steps = -1;  ///< test hook: stop as if interrupted after this step (-1 = off)
  const volatile std::sig_atomic_t* stop_flag = nullptr;  ///< set by a signal handler
  std::function<void(const Progress&)> progress;           ///< called about twice a second, and once at the end
  /// Called on the built System before the Simulation is made (e.g. tests adding force terms); on resume the
  /// same terms must be added so that their histories can be restored.
  std::function<void(integrate::System&)> add_terms;
};

struct RunReport {
  enum class Status { completed, unfinished, unstable };
  Status status = Status::completed;
  std::string message;          ///< one or more lines for the user
  std::string result_path;      ///< written when completed
  std::string checkpoint_path;  ///< written when unfinished / unstable ("" if none)
  std::string stop_reason;      ///< unfinished: "budget", "interrupt" or "test"
  std::int64_t steps = 0;
  double time = 0.0;            ///< simulated time reached [s]
  double dt = 0.0;
  int threads = 1;
  double wall_time_s = 0.0;     ///< all chunks
  std::vector<std::string> warnings;
};

/// Runs (or resumes) a case. Throws InputError for a refused run (nothing written) and Error for I/O failures.
RunReport run_case(const RunOptions& options);

}  // namespace ridgedem::run
