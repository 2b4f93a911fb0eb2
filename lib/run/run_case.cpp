// ridgedem/run/run_case.cpp — the run loop with its observers, checkpoints and resume (see run_case.hpp).
#include "run/run_case.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "core/error.hpp"
#include "io/case_reader.hpp"
#include "io/checkpoint.hpp"
#include "io/result_file.hpp"
#include "run/checkpoint_policy.hpp"
#include "run/ledger_monitor.hpp"
#include "run/progress_reporter.hpp"
#include "run/resumed_simulation.hpp"
#include "run/run_setup.hpp"
#include "run/sampler.hpp"
#include "run/scene_observers.hpp"
#include "run/stable_step_monitor.hpp"
#include "scene/scene_builder.hpp"

namespace ridgedem::run {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

/// Keys that may differ between a checkpoint's case and the case of its continuation: none of them changes the
/// scene or the state; run.dt (and run.dt_safety for dt = "auto") change the step from the restart on
/// (Simulation::change_step, lib/MODEL.md §6), run.allow_unstable and run.ledger_tolerance the tests applied to it,
/// output.xdmf / output.vertices only the final write; run.damping_velocity and run.damping_iterations how the
/// damping forces are evaluated from the restart on (lib/MODEL.md §6.5: F^n is kept as the checkpoint holds it),
/// water.drag_interval how often the drag is evaluated from the restart on (§5: the held force is the history's).
const std::vector<std::string> kResumeMutable = {
    "run.duration", "run.threads", "run.dt", "run.dt_safety", "run.allow_unstable", "run.ledger_tolerance",
    "run.damping_velocity", "run.damping_iterations", "water.drag_interval", "output.checkpoint_every",
    "output.checkpoint_wall_interval", "output.checkpoint_file", "output.xdmf", "output.vertices"};
const char* const kResumeMutableText =
    "only run.duration, run.threads, run.dt, run.dt_safety, run.allow_unstable, run.ledger_tolerance, "
    "run.damping_velocity, run.damping_iterations, water.drag_interval, output.checkpoint_*, output.xdmf and "
    "output.vertices";

bool sets_key(const std::vector<std::string>& overrides, const std::string& key) {
  for (const std::string& o : overrides)
    if (o.substr(0, o.find('=')) == key) return true;
  return false;
}

std::uint64_t new_run_token() {
  std::random_device rd;
  const auto now = static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
  return (static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^ now ^ (static_cast<std::uint64_t>(::getpid()) << 17);
}

std::string fmt(double x, int prec = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", prec, x);
  return b;
}

/// The case of the run: the file, or the checkpoint's resolved case with the allowed overrides.
scene::CaseSpec read_spec(const RunOptions& opt, const io::Checkpoint* cp) {
  if (!cp) {
    if (opt.case_path.empty()) throw InputError("CASE", "(missing)", "a case file is required (or --resume CHECKPOINT)");
    return io::read_case_file(opt.case_path, opt.overrides);
  }
  for (const std::string& o : opt.overrides) {
    const std::string key = o.substr(0, o.find('='));
    if (std::find(kResumeMutable.begin(), kResumeMutable.end(), key) == kResumeMutable.end())
      throw InputError(key, o.substr(std::min(o.size(), key.size() + 1)),
                       std::string("a resumed run continues the checkpoint's case (its scene and state); ") +
                           kResumeMutableText + " may be set");
  }
  // The checkpoint's text is the case in force (run.fidelity's values included): not re-applied.
  scene::CaseSpec spec = io::read_resolved_case_text(cp->case_text, cp->case_source, cp->base_dir, opt.overrides);
  if (!opt.case_path.empty()) {
    const scene::CaseSpec given = io::read_case_file(opt.case_path, opt.overrides);
    const std::string diff = io::first_difference(spec.values, given.values, kResumeMutable);
    if (!diff.empty())
      throw InputError(diff, "(differs from the checkpoint)",
                       std::string("a resumed run must continue the same case; ") + kResumeMutableText +
                           " may change");
  }
  if (spec.run.duration < cp->sim.time - 0.5 * cp->sim.dt)
    throw InputError("run.duration", fmt(spec.run.duration),
                     "is shorter than the time the checkpoint has reached (t = " + fmt(cp->sim.time) + " s)");
  return spec;
}

}  // namespace

RunReport run_case(const RunOptions& opt) {
  RunReport report;
  // ---- 1. Case, threads and paths: everything is checked before anything is written.
  std::optional<io::Checkpoint> cp;
  if (!opt.resume_path.empty()) {
    if (!fs::is_regular_file(opt.resume_path))
      throw InputError("--resume", opt.resume_path, fs::is_directory(opt.resume_path) ? "is a directory" : "no such file");
    cp = io::read_checkpoint(opt.resume_path);
  }
  const scene::CaseSpec spec = read_spec(opt, cp ? &*cp : nullptr);
  const bool cli_threads = opt.threads >= 0;
  const int threads = apply_threads(cli_threads ? opt.threads : spec.run.threads,
                                    cli_threads ? "--threads" : "run.threads", report.warnings);
  report.threads = threads;
  if (cp && cp->threads != threads)
    report.warnings.push_back("the checkpoint was written with " + std::to_string(cp->threads) +
                              " threads and this run uses " + std::to_string(threads) +
                              ": the continuation is valid but not bit-identical to an uninterrupted run");

  std::string out_arg = opt.out_path;
  if (out_arg.empty() && cp) out_arg = (fs::absolute(opt.resume_path).parent_path() / cp->result_name).string();
  const std::string out = check_result_path(out_arg);
  std::string cp_arg, cp_key;
  if (!opt.checkpoint_path.empty()) {
    cp_arg = opt.checkpoint_path, cp_key = "--checkpoint";
  } else if (cp) {
    cp_arg = opt.resume_path, cp_key = "--resume";
  } else if (!spec.output.checkpoint_file.empty()) {
    cp_arg = (fs::path(spec.base_dir) / spec.output.checkpoint_file).string(), cp_key = "output.checkpoint_file";
  } else {
    cp_arg = default_checkpoint_path(out), cp_key = "--out";
  }
  const std::string cp_path = check_checkpoint_path(cp_arg, out, cp_key);
  if (!cp && fs::exists(cp_path))
    throw InputError(cp_key, cp_arg, "the checkpoint " + cp_path + " of an earlier run is there: continue that run "
                     "with --resume " + cp_path + ", or remove the file");

  // ---- 2. Scene and Simulation.
  scene::BuiltScene built = scene::build_scene(spec);
  if (opt.add_terms) opt.add_terms(built.system);
  const scene::Interactions ix = built.interactions;  // pointers into the terms: stable when the System moves
  if (ix.coupling) ix.coupling->set_exposed_faces(&built.system.exposed_faces);  // so a restore fills the drag mask
  const std::uint64_t hash = scene_hash(built.system);  // before the System moves into the Simulation
  const integrate::SimulationParams params = scene::simulation_params(spec, built);  // the resolved step
  std::optional<integrate::Simulation> simopt;
  bool step_changed = false;
  if (cp) {
    simopt.emplace(resumed_simulation(built, *cp, params, "--resume", opt.resume_path));
    // A step given at the resume (run.dt, or run.dt_safety with dt = "auto") is the step from now on; it was
    // resolved and checked against the case's estimate like a new run's (scene::build_scene). Without one the
    // checkpoint's step continues (bit for bit).
    step_changed = (sets_key(opt.overrides, "run.dt") || sets_key(opt.overrides, "run.dt_safety")) &&
                   params.dt != cp->sim.dt;
    if (step_changed) simopt->change_step(params.dt);
  } else {
    simopt.emplace(std::move(built.system), params);
  }
  integrate::Simulation& sim = *simopt;
  if (ix.coupling) ix.coupling->set_exposed_faces(&sim.system().exposed_faces);
  const double dt = sim.dt();
  const double duration = spec.run.duration;
  report.dt = dt;

  // ---- 3. Observers: the scene kind's set, then the sampler, the checkpoint policy and the progress reporter.
  SceneObservers so = scene_observers(built, spec, sim.system().state.size());
  std::vector<Column> columns = base_columns();
  for (Column& c : so.columns) columns.push_back(std::move(c));
  StableStepMonitor stable(spec.run.stable_step_interval);
  columns.push_back(stable.column());
  Sampler sampler(std::move(columns), spec.output.series_interval, spec.output.snapshot_interval, ix.beams);
  CheckpointPolicy policy({spec.output.checkpoint_every, spec.output.checkpoint_wall_interval, opt.wall_budget_s,
                           opt.interrupt_after_steps, opt.stop_flag});
  std::vector<const Observer*> describers;
  for (const auto& o : so.observers) describers.push_back(o.get());
  describers.push_back(&stable);
  ProgressReporter progress(opt.progress, duration, describers);
  // The ledger monitor checks on the guard's schedule, after the sampler has taken the run's first row.
  LedgerMonitor ledger(spec.run.ledger_tolerance, integrate::GuardParams{}.interval);
  if (step_changed) ledger.rebase(sim);  // the new step's drift from the change on (ledger_monitor.hpp)
  std::vector<Observer*> observers;
  for (const auto& o : so.observers) observers.push_back(o.get());
  observers.push_back(&sampler);
  observers.push_back(&ledger);
  observers.push_back(&stable);
  observers.push_back(&policy);
  observers.push_back(&progress);

  io::RunRecord record;
  if (cp) {
    record = std::move(cp->record);
    stable.resumed(record);
    const auto expected = sampler.empty_series();
    bool same = record.series.size() == expected.size();
    for (std::size_t c = 0; same && c < expected.size(); ++c) same = record.series[c].name == expected[c].name;
    if (!same) throw InputError("--resume", opt.resume_path, "its series columns differ from this build's");
  } else {
    record.series = sampler.empty_series();
    for (Observer* o : observers) o->start(sim, record);
  }

  const std::uint64_t token = cp ? cp->run_token : new_run_token();
  // What run.fidelity changed when the run started (a resumed run does not apply it again: read_spec).
  const std::string fidelity_changes = cp ? cp->fidelity_changes : spec.fidelity.summary();
  const double wall_before = cp ? cp->wall_time_s : 0.0;
  const auto t0 = Clock::now();
  auto wall = [&]() { return wall_before + std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto delta_at = [&](double t) { return built.ridging ? built.ridging->params.velocity * t : -1.0; };
  // The record moves into the checkpoint for the write and back (no copy of the results so far).
  auto checkpoint = [&](const std::string& reason) {
    io::Checkpoint c;
    c.case_text = io::resolved_case_text(spec.values);
    c.case_source = spec.source;
    c.base_dir = spec.base_dir;
    c.result_name = fs::path(out).filename().string();
    c.fidelity_changes = fidelity_changes;
    c.run_token = token;
    c.scene_hash = hash;
    c.threads = threads;
    c.wall_time_s = wall();
    c.reason = reason;
    c.duration = duration;
    c.delta = delta_at(sim.time());
    c.state = io::dynamic_state(sim.system().state);
    c.sim = sim.checkpoint();
    for (const auto& t : sim.system().terms) c.terms.push_back({t->name(), t->save_history()});
    return c;
  };
  auto save = [&](io::Checkpoint&& c, const std::string& path) {
    c.record = std::move(record);
    try {
      io::write_checkpoint(path, c);
    } catch (...) {
      record = std::move(c.record);
      throw;
    }
    record = std::move(c.record);
  };

  // ---- 4. Loop.
  auto done = [&]() { return sim.time() >= duration - 0.5 * dt; };
  std::string stop;
  try {
    while (!done()) {
      sim.step();
      Action a = Action::none;
      for (Observer* o : observers) a = std::max(a, o->after_step(sim, record));
      if (a == Action::stop) {
        stop = policy.reason();
        break;
      }
      if (a == Action::checkpoint) {
        // A state that went bad between guard checks is never written over the last good checkpoint: it is
        // handled as the instability it is (the guard's own schedule, part of the checkpoint, stays untouched).
        std::string what;
        if (const auto bad = integrate::InstabilityGuard::first_non_finite(sim.system().state, what); bad >= 0)
          throw InstabilityError("non-finite state at t = " + fmt(sim.time()) + " s (step " +
                                 std::to_string(sim.step_index()) + "): particle " + std::to_string(bad) +
                                 " has a non-finite " + what + ", found when writing a checkpoint");
        save(checkpoint("periodic"), cp_path);
        policy.written();
      }
    }
  } catch (const InstabilityError& e) {
    progress.close(sim);
    report.status = RunReport::Status::unstable;
    report.steps = sim.step_index();
    report.time = sim.time();
    report.wall_time_s = wall();
    report.message = e.what();
    if (const integrate::GoodState* good = sim.last_good()) {
      io::Checkpoint c = checkpoint("instability");
      c.state = io::dynamic_state(good->state);
      c.sim = good->checkpoint;
      c.delta = delta_at(good->checkpoint.time);
      for (std::size_t i = 0; i < c.terms.size() && i < good->term_histories.size(); ++i)
        c.terms[i].blob = good->term_histories[i];
      for (Observer* o : observers) o->rewind(good->checkpoint.time, good->checkpoint.step, dt, record);
      const std::string path = unstable_checkpoint_path(cp_path);
      try {
        save(std::move(c), path);
        report.checkpoint_path = path;
        report.message += "\nlast good state (t = " + fmt(good->checkpoint.time) + " s, step " +
                          std::to_string(good->checkpoint.step) + ") written to " + path;
      } catch (const Error& w) {
        report.message += std::string("\nno checkpoint of the last good state: ") + w.what();
      }
    }
    return report;
  }
  progress.close(sim);
  report.steps = sim.step_index();
  report.time = sim.time();

  if (!stop.empty()) {
    save(checkpoint(stop), cp_path);
    report.status = RunReport::Status::unfinished;
    report.stop_reason = stop;
    report.checkpoint_path = cp_path;
    report.wall_time_s = wall();
    const std::string why = stop == "budget"      ? "the wall budget of " + fmt(opt.wall_budget_s) + " s is spent"
                            : stop == "interrupt" ? "interrupted"
                                                  : "stopped by the test hook";
    report.message = why + " at t = " + fmt(sim.time()) + " s (step " + std::to_string(sim.step_index()) + " of " +
                     fmt(std::ceil(duration / dt - 0.5), 12) + "); checkpoint written to " + cp_path +
                     "; continue with: ridgedem run --resume " + cp_path + " --out " + out;
    return report;
  }

  // ---- 5. Completion: final samples and groups, then the result file in one go.
  io::RunMeta meta;
  meta.case_text = io::resolved_case_text(spec.values);
  meta.case_name = spec.info.name;
  meta.set = spec.info.set;
  meta.lambda = spec.info.lambda;
  meta.seed = spec.run.seed;
  meta.threads = threads;
  meta.case_source = spec.source;
  meta.fidelity = spec.fidelity.name;
  meta.fidelity_changes = fidelity_changes;
  for (Observer* o : observers) o->finish(sim, record, meta);
  // The stable-step estimate at the state this run (or this chunk, on a resume) started from: for a resumed
  // rubble pile it is the estimate with its contacts (validation/stability/estimate reads it).
  meta.extra.push_back({"dt_crit_start", sim.stable_step().dt_crit});
  report.wall_time_s = wall();
  // What users colour by in ParaView: each body's floe or ridging group, and the two particles of each beam.
  std::vector<std::int32_t> body_floe(sim.system().state.size(), -1), beam_i, beam_j;
  for (std::size_t f = 0; f < built.floes.size(); ++f)
    for (std::int32_t p : built.floes[f].particles) body_floe[p] = static_cast<std::int32_t>(f);
  if (const auto& rs = built.ridging) {
    for (std::int32_t p : rs->floe) body_floe[p] = 0;
    body_floe[rs->rigid] = 1;
    for (std::int32_t p : rs->side) body_floe[p] = 2;
    for (std::int32_t p : rs->pusher) body_floe[p] = 3;
  }
  if (ix.beams)
    for (std::size_t b = 0; b < ix.beams->size(); ++b) {
      beam_i.push_back(ix.beams->beam(b).i);
      beam_j.push_back(ix.beams->beam(b).j);
    }
  io::ResultContent content{&sim.system().shapes->body, &sim.system().state.shape, spec.output.vertices,
                            spec.output.xdmf, token, &body_floe, ix.beams ? &beam_i : nullptr,
                            ix.beams ? &beam_j : nullptr};
  io::write_result(out, content, record, meta, report.wall_time_s, sim.step_index(), dt);
  std::error_code ec;
  if (fs::exists(cp_path)) fs::remove(cp_path, ec);  // the run is complete: its checkpoint is obsolete
  report.status = RunReport::Status::completed;
  report.result_path = out;
  return report;
}

}  // namespace ridgedem::run
