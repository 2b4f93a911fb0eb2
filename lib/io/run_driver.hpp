// ridgedem/io/run_driver.hpp — runs a case end to end: case file -> scene -> Simulation -> result file, with
// output sampling, periodic/interrupt checkpoints and resume. `ridgedem run` is a thin wrapper around it.
//
// Order of work: the case is read, validated and built, and the Simulation is constructed (which refuses an
// unstable dt) BEFORE any file is created, so a refused case writes nothing. The result is written under
// "<out>.part" and renamed when complete (io/result_writer.hpp).
//
// Sampling: with interval I > 0 a series row (snapshot) is taken after the step at time t whenever
// k_t = floor((t + dt/2) / I) has reached the next index k, which then becomes k_t + 1; the state at t = 0 is
// sampled; the final state is always sampled. I = 0: series every step; snapshots first and last only.
// Checkpoints are written after the sampling of a step: every output.checkpoint_every steps, every
// output.checkpoint_wall_interval wall seconds, when *stop_flag becomes non-zero (SIGINT/SIGTERM), and at
// `interrupt_after_steps` (test hook). An interrupt leaves the checkpoint and "<out>.part" and returns
// Status::interrupted; an InstabilityError writes a checkpoint of the Simulation's last good state and returns
// Status::unstable. Resuming (resume_path) continues bit for bit with the same build and thread count: the
// resumed result file equals the uninterrupted one except for /meta wall_time_s.
#pragma once
#include <csignal>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "integrate/system.hpp"

namespace ridgedem::io {

struct RunOptions {
  std::string case_path;
  std::vector<std::string> overrides;  ///< "section.key=value"
  std::string out_path;                ///< final result path (RESULT.h5)
  std::string resume_path;             ///< checkpoint to continue from ("" = fresh run)
  int threads = -1;                    ///< > 0 overrides run.threads; 0 = OpenMP default; -1 = as the case says
  bool progress = false;               ///< progress line on stderr
  std::int64_t interrupt_after_steps = -1;  ///< test hook: behave as if interrupted after this step (-1 = off)
  const volatile std::sig_atomic_t* stop_flag = nullptr;  ///< set by a signal handler
  /// Called on the built System before the Simulation is made (e.g. tests adding force terms); on resume the
  /// same terms must be added so that their histories can be restored.
  std::function<void(integrate::System&)> add_terms;
};

struct RunReport {
  enum class Status { completed, interrupted, unstable };
  Status status = Status::completed;
  std::string message;          ///< one or more lines for the user
  std::string result_path;      ///< written when completed
  std::string checkpoint_path;  ///< written when interrupted / unstable ("" if none)
  std::int64_t steps = 0;
  double time = 0.0;            ///< simulated time reached [s]
  double dt = 0.0;
  int threads = 1;
  double wall_time_s = 0.0;
  std::vector<std::string> warnings;
};

/// Runs (or resumes) a case. Throws InputError for a refused case (nothing written) and Error for I/O failures.
RunReport run_case(const RunOptions& options);

/// The checkpoint path used for a result path when output.checkpoint_file is empty: "<dir>/<stem>.checkpoint.h5".
std::string default_checkpoint_path(const std::string& out_path);

}  // namespace ridgedem::io
