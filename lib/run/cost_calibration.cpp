// ridgedem/run/cost_calibration.cpp — see cost_calibration.hpp.
#include "run/cost_calibration.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <limits>

#include "core/build_info.hpp"
#include "core/error.hpp"
#include "io/case_reader.hpp"
#include "io/cost_calibration_file.hpp"
#include "run/resumed_simulation.hpp"
#include "scene/scene_builder.hpp"

namespace ridgedem::run {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

const std::string& scene_text(const std::string& name) {
  for (const auto& [n, text] : calibration_scene_texts())
    if (n == name) return text;
  throw Error("no built-in calibration scene '" + name + "'");
}

/// Wall µs of one evaluation of `term` on the current state (the fastest of `reps`).
double time_term(ForceTerm* term, integrate::Simulation& sim, int reps) {
  if (!term) return 0.0;
  const ForceContext ctx{sim.time(), sim.dt(), sim.step_index()};
  ParticleState& s = sim.system().state;
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    term->accumulate(ctx, s);
    best = std::min(best, since(t0));
  }
  return 1e6 * best;
}

/// The fastest-block timing of `sim` (see the header).
CalibrationScene time_steps(const std::string& name, integrate::Simulation& sim, const scene::Interactions& ix,
                            double seconds) {
  CalibrationScene cs;
  cs.name = name;
  // Blocks of about 1 ms (at most 10 steps, at least 1); the fastest block's time per step and the counts right
  // after it: on a shared machine a block that lost the processor is slower, never faster, so the fastest is the
  // machine's own cost (a block much longer than a scheduler slice would rarely run uninterrupted).
  auto t0 = Clock::now();
  for (int k = 0; k < 3; ++k) sim.step();
  const double first = since(t0) / 3.0;
  cs.steps += 3;
  const int per_block = std::clamp(static_cast<int>(1e-3 / std::max(first, 1e-9)), 1, 10);
  double wall = 0.0, best = std::numeric_limits<double>::infinity();
  long long blocks = 0;
  while ((wall < seconds || blocks < 5) && cs.steps < 200000) {
    t0 = Clock::now();
    for (int k = 0; k < per_block; ++k) sim.step();
    const double el = since(t0);
    wall += el;
    cs.steps += per_block;
    ++blocks;
    if (el < best) {
      best = el;
      cs.counts = count_kinds(sim.system().state, ix.beams, ix.contact);
    }
  }
  cs.step_us = 1e6 * best / per_block;
  const int reps = std::clamp(static_cast<int>(0.1 * seconds * 1e6 / std::max(cs.step_us, 1.0)), 5, 200);
  cs.beams_us = time_term(ix.beams, sim, reps);
  cs.contact_us = time_term(ix.contact, sim, reps);
  sim.evaluate_forces();  // F^n consistent again (the terms above were evaluated out of turn)
  return cs;
}

CalibrationScene time_scene(const std::string& name, double seconds, const std::vector<std::string>& sets = {}) {
  const std::string source = "cases/calibration/" + name + ".toml";
  const scene::CaseSpec spec = io::read_case_text(scene_text(name), source, ".", sets);
  scene::BuiltScene built = scene::build_scene(spec);
  const scene::Interactions ix = built.interactions;
  integrate::Simulation sim(std::move(built.system), scene::simulation_params(spec, built));
  if (ix.coupling) ix.coupling->set_exposed_faces(&sim.system().exposed_faces);
  sim.run_until(spec.run.duration);  // warm-up: the scene's own set-up time, not timed
  return time_steps(name, sim, ix, seconds);
}

CalibrationScene time_checkpoint(const std::string& path, double seconds) {
  ResumedState r = resume_checkpoint(path);
  for (int k = 0; k < 10; ++k) r.sim.step();  // the first steps after a restore refill the caches
  return time_steps("rubble-state", r.sim, r.built.interactions, seconds);
}

double clamped(double x, const std::string& what, std::vector<std::string>& warnings) {
  if (x >= 0.0) return x;
  warnings.push_back(what + " came out negative (" + std::to_string(x) + " µs) and is taken as 0");
  return 0.0;
}

}  // namespace

double loaded_share() {
  static const double share = [] {
    const char* e = std::getenv("RIDGEDEM_CALIBRATION_MAX_LOAD");
    if (!e || !*e) return 0.25;
    char* end = nullptr;
    const double v = std::strtod(e, &end);
    if (end == e || *end || !(v >= 0.0 && v <= 1.0))
      throw InputError("RIDGEDEM_CALIBRATION_MAX_LOAD", e, "must be a number in [0, 1]");
    return v;
  }();
  return share;
}

Calibration calibrate_cost(double seconds, const std::string& rubble_state) {
  const auto t0 = Clock::now();
  const io::MachineCpu m0 = io::machine_cpu();
  const double own0 = io::process_cpu_seconds();
  Calibration cal;
  // The kinematic floe at two sizes: the per-step constant s (thread start-up of every parallel loop, serial
  // sums) and d per kinematic body from the two (the larger has 4x the cells).
  const CalibrationScene k = time_scene("kinematic", seconds);
  CalibrationScene k4 = time_scene("kinematic", seconds, {"floe.length=6.0", "floe.width=3.0"});
  k4.name = "kinematic-4x";
  const CalibrationScene i = time_scene("intact", seconds);
  const CalibrationScene r = rubble_state.empty() ? time_scene("rubble", seconds) : time_checkpoint(rubble_state, seconds);
  io::CostCalibration& c = cal.coefficients;
  const double k1 = k.step_us - k.beams_us - k.contact_us, k2 = k4.step_us - k4.beams_us - k4.contact_us;
  if (k4.counts.kinematic > k.counts.kinematic) {
    c.kinematic_us = clamped((k2 - k1) / (k4.counts.kinematic - k.counts.kinematic), "kinematic_us", cal.warnings);
    c.step_us = clamped(k1 - c.kinematic_us * k.counts.kinematic, "step_us", cal.warnings);
  } else if (k.counts.kinematic > 0) {
    c.kinematic_us = clamped(k1 / k.counts.kinematic, "kinematic_us", cal.warnings);
  }
  if (r.counts.contacts > 0) c.contact_us = r.contact_us / r.counts.contacts;
  else cal.warnings.push_back("the rubble scene had no contacts: contact_us = 0");
  if (i.counts.intact > 0)
    c.intact_us = clamped((i.step_us - c.step_us - c.kinematic_us * i.counts.kinematic - c.contact_us * i.counts.contacts -
                           c.rubble_us * i.counts.rubble) / i.counts.intact,
                          "intact_us", cal.warnings);
  if (r.counts.rubble > 0)
    c.rubble_us = clamped((r.step_us - c.step_us - c.intact_us * r.counts.intact - c.contact_us * r.counts.contacts -
                           c.kinematic_us * r.counts.kinematic) / r.counts.rubble,
                          "rubble_us", cal.warnings);
  else cal.warnings.push_back("the rubble scene has no rubble: rubble_us = intact_us"), c.rubble_us = c.intact_us;
  // e: the intact scene again with mid-step damping (lib/MODEL.md §6.5; its step is larger, its cost per step is
  // that of the same floe plus the damping solve), per intact or rubble particle.
  CalibrationScene m = time_scene("intact", seconds, {"run.damping_velocity=midpoint"});
  m.name = "intact-mid";
  if (m.counts.intact + m.counts.rubble > 0)
    c.midpoint_us = clamped((m.step_us - i.step_us) / (m.counts.intact + m.counts.rubble), "midpoint_us", cal.warnings);
  c.machine = io::machine_name();
  c.threads = omp_get_max_threads();
  c.date = utc_now();
  c.commit = build_info::commit();
  cal.scenes = {k, k4, i, r, m};
  c.seconds = since(t0);
  const io::MachineCpu m1 = io::machine_cpu();
  const double own = io::process_cpu_seconds() - own0, total = m1.total - m0.total;
  cal.others_share = total > 0.0 ? std::max(0.0, (m1.busy - m0.busy - own) / total)
                                 : std::numeric_limits<double>::quiet_NaN();
  return cal;
}

}  // namespace ridgedem::run
