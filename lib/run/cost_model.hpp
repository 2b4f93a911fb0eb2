// ridgedem/run/cost_model.hpp — a run's wall time from its particle-steps by kind (run/particle_steps.hpp) and
// the machine's per-kind costs (io/cost_calibration_file.hpp, run/cost_calibration.hpp):
//   wall = setup + Σ_steps ([s] + a N_intact + b N_rubble + c N_contacts + d N_kinematic [+ e (N_intact + N_rubble)]) +
//          estimates, the e term for runs with mid-step damping (run.damping_velocity = "midpoint"), s (the thread
//          start-up of the step's parallel loops) for scenes of at least kParallelMinParticles bodies (below, the
//          loops run serially: core/particle_owners.hpp),
// with setup the measured scene build and Simulation construction (its stable-step estimate), and estimates the
// stable-step re-estimates of the run (one per run.stable_step_interval of simulated time, each costing the
// measured construction's estimate scaled by the run's mean (intact + rubble + contacts) over the built scene's:
// the estimate works on the integrated bodies, their beams and contacts). cases/README.md "Cost of a run".
#pragma once
#include <cstddef>

#include "io/cost_calibration_file.hpp"
#include "run/particle_steps.hpp"

namespace ridgedem::run {

struct WallTime {
  double steps_s = 0.0;      ///< the steps' share [s]
  double setup_s = 0.0;      ///< [s]
  double estimates_s = 0.0;  ///< [s]
  double estimates = 0.0;    ///< re-estimates in the run
  double total_s = 0.0;      ///< [s]
};

/// Per-step cost [µs] of the kinds `k` under `c`; `midpoint`: the run uses mid-step damping.
double step_cost_us(const io::CostCalibration& c, const KindCounts& k, bool midpoint = false);

/// `setup_s`: measured build + construction [s]; `estimate_s`: one stable-step estimate at the start [s];
/// `estimate_interval`: run.stable_step_interval [s] (<= 0: none during the run); `bodies`: the scene's particle
/// count (every body: the step's loops run over all of them).
WallTime predict_wall_time(const ParticleSteps& ps, const io::CostCalibration& c, double dt, double setup_s,
                           double estimate_s, double estimate_interval, std::size_t bodies, bool midpoint = false);

}  // namespace ridgedem::run
