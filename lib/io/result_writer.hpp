// ridgedem/io/result_writer.hpp — writes the HDF5 result file (layout in io/result_layout.hpp) and its XDMF.
//
// A completed run's results (io/run_record.hpp) are written in one go (io/result_file.hpp) to "<result>.part";
// finish() completes /meta and /series, closes the file and renames it to the final name (rename(2) is atomic
// on one file system), then writes "<result stem>.xdmf" (also through a temporary name). No file ever stands
// under the final name half-written.
// The XDMF file shows every body as polygon faces (Topology "Mixed", one polygon cell per face) over the
// world vertex positions stored in each snapshot, as a temporal collection; ParaView's XDMF readers open it.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/particle_state.hpp"
#include "geometry/convex_polyhedron.hpp"
#include "io/run_record.hpp"

namespace ridgedem::io {

struct RunMeta {
  std::string case_text;  ///< the fully resolved case (TOML)
  std::string case_name, set;
  double lambda = 1.0;
  std::uint64_t seed = 0;
  int threads = 1;
  std::string case_source;  ///< path of the case file as given
  std::vector<std::pair<std::string, double>> extra;  ///< further numeric /meta attributes (h, ridge_length, ...)
};

/// One snapshot's data (world frame, whole-step values): N bodies.
struct SnapshotView {
  double time = 0.0;
  std::int64_t step = 0;
  const std::vector<Vec3>* x = nullptr;
  const std::vector<Quat>* q = nullptr;
  const std::vector<Vec3>* v = nullptr;
  const std::vector<Vec3>* omega = nullptr;
  const std::vector<geometry::ConvexPolyhedron>* world = nullptr;  ///< posed shapes (for vertices), optional
  const std::vector<std::uint8_t>* beam_state = nullptr;  ///< per beam: 0 intact, 1 softening, 2 broken; optional
  const std::vector<double>* beam_damage = nullptr;       ///< per beam: damage D ∈ [0, 1]; optional
};

class ResultWriter {
 public:
  /// Creates "<final_path>.part" and writes /shapes (body-frame shape table and the XDMF topology).
  /// `run_token` identifies the run (stored in the file and in checkpoints).
  ResultWriter(const std::string& final_path, const std::vector<geometry::ConvexPolyhedron>& shapes,
               const std::vector<std::int32_t>& shape_of_body, std::vector<SeriesColumn> columns,
               bool write_vertices, bool write_xdmf, std::uint64_t run_token);
  ~ResultWriter();
  ResultWriter(const ResultWriter&) = delete;
  ResultWriter& operator=(const ResultWriter&) = delete;

  void write_snapshot(const SnapshotView& s);
  /// Writes (or replaces) a group of datasets in the partial file.
  void write_group(const GroupData& g);
  /// Writes /meta and /series, closes, renames to the final name and writes the XDMF. wall_time_s: total.
  void finish(const RunMeta& meta, double wall_time_s, std::int64_t steps, double dt);
  /// Removes the partial file (a write that failed half-way leaves nothing behind).
  void discard();

  static std::string partial_path(const std::string& final_path) { return final_path + ".part"; }
  /// "<dir>/<stem>.xdmf" for "<dir>/<stem>.h5".
  static std::string xdmf_path(const std::string& final_path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Version of the HDF5 library linked in, e.g. "HDF5 1.10.8".
std::string hdf5_library_version();

}  // namespace ridgedem::io
