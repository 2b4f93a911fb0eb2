// `ridgedem run` — run (or resume) a case and write the HDF5 result (io/run_driver.hpp does the work).
// SIGINT/SIGTERM set a flag that the run loop checks after each step: it writes a checkpoint, leaves the
// partial result for a resume and exits 1. A second signal terminates at once (default action).
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <iostream>

#include "cli/args.hpp"
#include "core/error.hpp"
#include "io/run_driver.hpp"

namespace ridgedem::cli {
namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_signal(int sig) {
  g_stop = 1;
  std::signal(sig, SIG_DFL);
}

int parse_int(const std::string& opt, const std::string& s, long lo) {
  try {
    std::size_t pos = 0;
    const long v = std::stol(s, &pos);
    if (pos == s.size() && v >= lo && v <= 1000000000L) return static_cast<int>(v);
  } catch (const std::exception&) {
  }
  throw UsageError("run: option " + opt + " needs an integer >= " + std::to_string(lo) + ", got '" + s + "'");
}

int run_run(const std::vector<std::string>& argv) {
  Args args("run", argv, {"--quiet"}, {"--out", "--resume", "--threads", "--interrupt-after-steps"}, {"--set"});
  args.expect_positional(1, 1, "case file (usage: ridgedem run CASE.toml --out RESULT.h5)");
  io::RunOptions o;
  o.case_path = args.positional()[0];
  o.out_path = args.value("--out").value_or("");
  if (o.out_path.empty()) throw UsageError("run: missing --out RESULT.h5");
  o.overrides = args.values("--set");
  o.resume_path = args.value("--resume").value_or("");
  if (auto t = args.value("--threads")) o.threads = parse_int("--threads", *t, 1);
  if (auto k = args.value("--interrupt-after-steps")) o.interrupt_after_steps = parse_int("--interrupt-after-steps", *k, 0);
  const bool quiet = args.flag("--quiet");
  o.progress = !quiet && ::isatty(::fileno(stderr));
  o.stop_flag = &g_stop;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  const io::RunReport r = io::run_case(o);
  for (const auto& w : r.warnings) std::cerr << "ridgedem run: warning: " << w << "\n";
  switch (r.status) {
    case io::RunReport::Status::completed:
      if (!quiet)
        std::cout << "ridgedem run: wrote " << r.result_path << " (t = " << r.time << " s, " << r.steps
                  << " steps of dt = " << r.dt << " s, " << r.threads << " threads, " << r.wall_time_s
                  << " s wall)\n";
      return kExitOk;
    case io::RunReport::Status::interrupted:
      std::cerr << "ridgedem run: " << r.message << "\n";
      return kExitFailure;
    case io::RunReport::Status::unstable:
      std::cerr << "ridgedem run: error: " << r.message << "\n";
      return kExitFailure;
  }
  return kExitFailure;
}

CommandRegistrar reg{Command{
    "run", "run a case and write its HDF5 result",
    "usage: ridgedem run CASE.toml --out RESULT.h5 [--set section.key=value ...] [--quiet]\n"
    "                    [--resume CHECKPOINT.h5] [--threads N]\n\n"
    "Runs the case and writes RESULT.h5 (plus RESULT.xdmf for ParaView). The result is written as\n"
    "RESULT.h5.part and renamed when complete. A refused case (unknown key, bad value, unstable dt) writes\n"
    "nothing.\n\n"
    "  --out RESULT.h5        result file (required)\n"
    "  --set section.key=V    override a case value before validation (repeatable); V is TOML, a bare word\n"
    "                         is a string; body[i].key sets one [[body]], body.key every one\n"
    "  --resume CP.h5         continue an interrupted run from its checkpoint (same case and --out); bit for\n"
    "                         bit with the same thread count; run.duration may be extended\n"
    "  --threads N            OpenMP threads (overrides run.threads)\n"
    "  --quiet                no progress line and no summary\n"
    "  --interrupt-after-steps K  (testing) stop after step K as if interrupted, leaving a checkpoint\n\n"
    "Checkpoints (output.checkpoint_every steps, output.checkpoint_wall_interval seconds, and on\n"
    "SIGINT/SIGTERM) go to output.checkpoint_file or RESULT.checkpoint.h5. Exit status: 0 done, 1 refused,\n"
    "interrupted or unstable (a checkpoint of the last good state is written), 2 usage error.",
    20, run_run}};

}  // namespace
}  // namespace ridgedem::cli
