// `ridgedem run` — run (or resume) a case and write the HDF5 result (run/run_case.hpp does the work); this file
// parses the options, renders the progress line and reports. SIGINT/SIGTERM set a flag that the loop checks after
// each step: it writes a checkpoint and exits 3 (unfinished). A second signal terminates at once.
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "cli/args.hpp"
#include "core/error.hpp"
#include "run/run_case.hpp"

namespace ridgedem::cli {
namespace {

constexpr int kExitUnfinished = 3;
constexpr int kExitUnstable = 4;

volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_signal(int sig) {
  g_stop = 1;
  std::signal(sig, SIG_DFL);
}

std::int64_t parse_int(const std::string& opt, const std::string& s) {
  try {
    std::size_t pos = 0;
    const long long v = std::stoll(s, &pos);
    if (pos == s.size()) return v;
  } catch (const std::exception&) {
  }
  throw UsageError("run: option " + opt + " needs an integer, got '" + s + "'");
}

double parse_seconds(const std::string& opt, const std::string& s) {
  try {
    std::size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos == s.size() && std::isfinite(v) && v > 0.0) return v;
  } catch (const std::exception&) {
  }
  throw UsageError("run: option " + opt + " needs a positive number of seconds, got '" + s + "'");
}

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = static_cast<long>(s + 0.5);
  char b[32];
  std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return b;
}

/// The TTY status line: time, step, rate, time left and the scene's measurements (δ and F for ridging).
void render(const run::Progress& p) {
  std::fprintf(stderr, "\r  t = %.4g / %.4g s   step %lld / %lld   %.3g steps/s   remaining %s", p.time, p.duration,
               static_cast<long long>(p.step), static_cast<long long>(p.steps_total), p.steps_per_second,
               hms(p.remaining_s).c_str());
  for (const auto& [name, value] : p.values) std::fprintf(stderr, "   %s = %.4g", name.c_str(), value);
  std::fputs("   ", stderr);
  if (p.final) std::fputc('\n', stderr);
  std::fflush(stderr);
}

int run_run(const std::vector<std::string>& argv) {
  Args args("run", argv, {"--quiet"},
            {"--out", "--resume", "--checkpoint", "--threads", "--wall-budget", "--interrupt-after-steps"}, {"--set"});
  run::RunOptions o;
  o.resume_path = args.value("--resume").value_or("");
  args.expect_positional(o.resume_path.empty() ? 1 : 0, 1,
                         "case file (usage: ridgedem run CASE.toml --out RESULT.h5, or ridgedem run --resume CP.h5)");
  if (!args.positional().empty()) o.case_path = args.positional()[0];
  o.out_path = args.value("--out").value_or("");
  if (o.out_path.empty() && o.resume_path.empty()) throw UsageError("run: missing --out RESULT.h5");
  o.overrides = args.values("--set");
  o.checkpoint_path = args.value("--checkpoint").value_or("");
  if (auto t = args.value("--threads")) o.threads = parse_int("--threads", *t);
  if (auto b = args.value("--wall-budget")) o.wall_budget_s = parse_seconds("--wall-budget", *b);
  if (auto k = args.value("--interrupt-after-steps")) {
    o.interrupt_after_steps = parse_int("--interrupt-after-steps", *k);
    if (o.interrupt_after_steps < 0) throw UsageError("run: --interrupt-after-steps needs an integer >= 0");
  }
  const bool quiet = args.flag("--quiet");
  if (!quiet && ::isatty(::fileno(stderr))) o.progress = render;
  o.stop_flag = &g_stop;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  const run::RunReport r = run::run_case(o);
  for (const auto& w : r.warnings) std::cerr << "ridgedem run: warning: " << w << "\n";
  switch (r.status) {
    case run::RunReport::Status::completed:
      if (!quiet)
        std::cout << "ridgedem run: wrote " << r.result_path << " (t = " << r.time << " s, " << r.steps
                  << " steps of dt = " << r.dt << " s, " << r.threads << " threads, " << r.wall_time_s
                  << " s wall)\n";
      return kExitOk;
    case run::RunReport::Status::unfinished:
      std::cerr << "ridgedem run: " << r.message << "\n";
      return kExitUnfinished;
    case run::RunReport::Status::unstable:
      std::cerr << "ridgedem run: error: " << r.message << "\n";
      return kExitUnstable;
  }
  return kExitFailure;
}

CommandRegistrar reg{Command{
    "run", "run a case and write its HDF5 result",
    "usage: ridgedem run CASE.toml --out RESULT.h5 [--set section.key=value ...] [--threads N]\n"
    "                    [--checkpoint CP.h5] [--wall-budget SECONDS] [--quiet]\n"
    "       ridgedem run --resume CP.h5 [--out RESULT.h5] [--set run.duration=T] [--set run.dt=DT] ...\n\n"
    "Runs the case and writes RESULT.h5 (plus RESULT.xdmf for ParaView) when it completes. A refused case\n"
    "(unknown key, bad value, unstable dt, unusable path) writes nothing.\n\n"
    "  --out RESULT.h5        result file (required for a new run; an existing file that is not a ridgedem\n"
    "                         result is refused)\n"
    "  --set section.key=V    override a case value before validation (repeatable); V is TOML, a bare word\n"
    "                         is a string; body[i].key sets one [[body]], body.key every one\n"
    "  --resume CP.h5         continue a run from its checkpoint alone (it holds the resolved case and the\n"
    "                         results so far; it may have been moved to any folder or machine); the case file\n"
    "                         is optional and must match; only run.duration (not below the time reached),\n"
    "                         run.threads, run.dt, run.dt_safety, run.allow_unstable, run.ledger_tolerance,\n"
    "                         run.damping_velocity, run.damping_iterations, water.drag_interval,\n"
    "                         output.checkpoint_*, output.xdmf and output.vertices may be set, any other key\n"
    "                         is refused by name; --out defaults to the run's result name beside the\n"
    "                         checkpoint. Bit for bit with the same build and threads. A run.dt (or\n"
    "                         run.dt_safety) given here is the step from the checkpoint's time on, checked\n"
    "                         like a new run's (a step above the estimate needs run.allow_unstable = true):\n"
    "                         the way to probe one state at several steps (scripts/critical-step --from)\n"
    "  --checkpoint CP.h5     where checkpoints go (default: output.checkpoint_file, the resumed file, or\n"
    "                         RESULT.checkpoint.h5); refused if its folder is missing or not writable\n"
    "  --wall-budget S        work at most S wall seconds, then checkpoint and exit 3 (a chunk of a long run)\n"
    "  --threads N            OpenMP threads (overrides run.threads; same rule: 0 = all cores)\n"
    "  --quiet                no progress line and no summary\n"
    "  --interrupt-after-steps K  (testing) stop after step K as if interrupted, leaving a checkpoint\n\n"
    "Checkpoints are written every output.checkpoint_every steps, every output.checkpoint_wall_interval\n"
    "seconds, at the wall budget and on SIGINT/SIGTERM. Exit status: 0 done (the checkpoint is removed),\n"
    "1 refused or failed, 2 usage error, 3 unfinished (checkpoint written: continue with --resume),\n"
    "4 unstable (the last good state is written to CP.unstable.h5; the last checkpoint is kept).",
    20, run_run}};

}  // namespace
}  // namespace ridgedem::cli
