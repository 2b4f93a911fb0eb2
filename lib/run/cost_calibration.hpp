// ridgedem/run/cost_calibration.hpp — the per-kind costs of the cost model (run/cost_model.hpp) timed on this
// machine with the current thread count, on three built-in scenes (cases/calibration/*.toml, compiled in):
//   kinematic — a kinematic floe moving at constant velocity: d = (step − beams − contact) / N_kinematic (the
//               beams between two kinematic cells are taken out: the kinematic far field has none);
//   intact    — a free floating bonded floe, no contacts: a = (step − d N_kinematic − c N_contacts) / N_intact;
//   rubble    — a floe of almost no strength pushed against the rigid floe, broken into a pile of loose cells
//               (or a checkpoint given by the caller): c = contact term / N_contacts,
//               b = (step − a N_intact − c N_contacts − d N_kinematic) / N_rubble.
// Each scene runs its case's run.duration first (set-up and warm-up, not timed), then whole steps for about
// `seconds` of wall time in blocks of about 1 ms (1–10 steps), then its beam and contact terms alone
// (ForceTerm::accumulate on the state reached). Every time is the fastest block or evaluation (wall): on a shared machine preemption only adds
// time, so the minimum is the machine's own cost, and the prediction is that of a run with the cores to itself.
// Coefficients are clamped at 0.
#pragma once
#include <string>
#include <vector>

#include "io/cost_calibration_file.hpp"
#include "run/kind_counts.hpp"

namespace ridgedem::run {

struct CalibrationScene {
  std::string name;
  KindCounts counts;           ///< right after the fastest block
  long long steps = 0;         ///< timed steps
  double step_us = 0.0;        ///< wall µs per whole step (fastest block)
  double beams_us = 0.0;       ///< wall µs per evaluation of the beam term alone
  double contact_us = 0.0;     ///< wall µs per evaluation of the contact term alone
};

/// The share of the machine's CPU time used by others above which a calibration counts as a loaded machine's and
/// is not stored: 0.25 (half a core of another process on this project's 2-core machines already stretches the
/// fastest blocks: a calibration taken beside two runs and a chart booked 52 µs a contact against 0.39 quiet), or
/// the environment's RIDGEDEM_CALIBRATION_MAX_LOAD (a number in [0, 1]; 1 stores always: the cli rung, which runs
/// beside other tests).
double loaded_share();

struct Calibration {
  io::CostCalibration coefficients;  ///< machine, threads (OpenMP now), date, commit filled in
  std::vector<CalibrationScene> scenes;
  std::vector<std::string> warnings;  ///< e.g. a coefficient clamped at 0
  /// Share of the machine's CPU time that other processes used while it ran [-] (io::machine_cpu minus this
  /// process's; NaN where /proc/stat cannot be read, and then stored). Above loaded_share() the timings are a
  /// loaded machine's.
  double others_share = 0.0;
  bool loaded() const { return others_share > loaded_share(); }
};

/// Times the three scenes for about `seconds` wall seconds each (after their warm-up) with the OpenMP threads in
/// force. `rubble_state`: a checkpoint (e.g. bench/data/rubble-state.h5, a ridge in its second phase) to time
/// instead of the built-in rubble scene, resumed through run::resume_checkpoint: its rubble and contacts are a
/// real keel's, whose contacts cost more than the built-in pile's (bench/README.md). Throws Error if a scene
/// does not build or the checkpoint is refused.
Calibration calibrate_cost(double seconds, const std::string& rubble_state = "");

/// The built-in scenes' TOML texts by name (generated from cases/calibration/ at build time).
const std::vector<std::pair<std::string, std::string>>& calibration_scene_texts();

}  // namespace ridgedem::run
