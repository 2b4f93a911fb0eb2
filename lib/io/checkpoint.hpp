// ridgedem/io/checkpoint.hpp — the complete state needed to continue a run bit for bit, as an HDF5 file.
//
// Contents: the resolved case text (and where it came from), the run token that ties the checkpoint to the
// partial result file, the thread count, the particle state (x, q, the half-step velocities v^{n−½},
// omega^{n−½}, and force/torque = F^n, which the restart does not re-evaluate), the integrator's own state
// (integrate::SimulationCheckpoint: t, n, dt, l^{n−½}, work_in, drag and guard histories), the output
// counters and the series so far, and one opaque history blob per System force term
// (ForceTerm::save_history) for later issues. Written to "<path>.tmp" and renamed, so a checkpoint on disk is
// always complete (the previous one survives an interrupted write).
// Continuing bit for bit needs the same build and the same thread count (recorded; the driver warns).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/particle_state.hpp"
#include "integrate/simulation.hpp"
#include "io/result_writer.hpp"

namespace ridgedem::io {

struct TermHistory {
  std::string name;                ///< ForceTerm::name()
  std::vector<std::uint8_t> blob;  ///< ForceTerm::save_history()
};

struct Checkpoint {
  // Identity of the run
  std::string case_text;    ///< resolved case (TOML)
  std::string case_source;  ///< the case file as given
  std::string base_dir;     ///< folder of the case file
  std::string result_path;  ///< final path of the result being written
  std::uint64_t run_token = 0;
  int threads = 1;
  double wall_time_s = 0.0;  ///< wall time spent so far (all segments)
  std::string reason;        ///< "periodic", "interrupt", "instability", "test"
  // Simulation
  ParticleState state;
  integrate::SimulationCheckpoint sim;
  std::vector<TermHistory> terms;
  // Output
  std::int64_t next_series = 0;    ///< index k of the next series sample (at k · series_interval)
  std::int64_t next_snapshot = 0;  ///< index k of the next snapshot
  std::vector<SeriesColumn> series;
  std::vector<double> snapshot_times;
};

/// Writes atomically (temporary name, then rename).
void write_checkpoint(const std::string& path, const Checkpoint& cp);
/// Reads a checkpoint; throws Error with the path if it is missing or not a ridgedem checkpoint.
Checkpoint read_checkpoint(const std::string& path);

}  // namespace ridgedem::io
