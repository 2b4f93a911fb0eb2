// ridgedem/io/run_record.hpp — the results of a run so far, held in memory: what a checkpoint carries so that it
// alone continues the run, and what the result file is written from when the run completes.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace ridgedem::io {

/// One scalar series column.
struct SeriesColumn {
  std::string name;  ///< e.g. "time", "E_kinetic"
  std::string unit;  ///< e.g. "s", "J", "1"
  std::vector<double> values;
};

/// A group of float64 datasets with numeric attributes (e.g. /profiles/<k>, /beams, /failures), written whole.
struct GroupData {
  struct Dataset {
    std::string name;
    std::vector<double> values;        ///< row-major
    std::vector<std::uint64_t> dims;   ///< empty = 1-D of values.size()
    std::string unit;
  };
  std::string path;  ///< absolute, e.g. "/profiles/3"; parents are created
  std::vector<std::pair<std::string, double>> attrs;
  std::vector<Dataset> datasets;
};

/// The state of every body at one sampling time (world frame, whole-step velocities), and of every beam.
/// Vertices are not kept: they follow from the shapes and the poses when the result is written.
struct StateSnapshot {
  double time = 0.0;
  std::int64_t step = 0;
  std::vector<Vec3> x, v, omega;
  std::vector<Quat> q;
  std::vector<std::uint8_t> beam_state;  ///< per beam: 0 intact, 1 softening, 2 broken (empty without beams)
  std::vector<double> beam_damage;       ///< per beam: damage D ∈ [0, 1]
};

struct RunRecord {
  std::vector<SeriesColumn> series;        ///< names and units fixed at the start; rows appended
  std::vector<StateSnapshot> snapshots;
  std::vector<GroupData> groups;           ///< written once each (later writes of the same path replace)
  std::int64_t next_series = 0;            ///< sample index k of the next series row (at k · interval)
  std::int64_t next_snapshot = 0;          ///< sample index of the next snapshot
  std::int64_t next_profile = 0;           ///< index of the next requested ridge profile

  /// Adds or replaces the group with g.path.
  void put_group(GroupData g) {
    for (auto& e : groups)
      if (e.path == g.path) {
        e = std::move(g);
        return;
      }
    groups.push_back(std::move(g));
  }
};

}  // namespace ridgedem::io
