// ridgedem/io/result_file.hpp — writes a completed run's result file from its in-memory record (RunRecord):
// shapes, series, snapshots (world vertices from the shapes posed at each snapshot), groups, /meta, XDMF.
// Layout: io/result_layout.hpp. A failure half-way removes the partial file and rethrows.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/convex_polyhedron.hpp"
#include "io/result_writer.hpp"
#include "io/run_record.hpp"

namespace ridgedem::io {

struct ResultContent {
  const std::vector<geometry::ConvexPolyhedron>* shapes = nullptr;  ///< body-frame shape table
  const std::vector<std::int32_t>* shape_of_body = nullptr;
  bool vertices = true, xdmf = true;
  std::uint64_t run_token = 0;
  /// Per body: [[floe]] index (−1 a [[body]]) or the ridging group (0 ice, 1 rigid, 2 side, 3 pusher); optional.
  const std::vector<std::int32_t>* body_floe = nullptr;
  /// Per beam: the two particles (for the per-particle damage fields); optional.
  const std::vector<std::int32_t>* beam_i = nullptr;
  const std::vector<std::int32_t>* beam_j = nullptr;
};

/// True if `path` is a ridgedem result file (complete or not): an HDF5 file with the result's run token.
bool is_result_file(const std::string& path);

void write_result(const std::string& path, const ResultContent& content, const RunRecord& record,
                  const RunMeta& meta, double wall_time_s, std::int64_t steps, double dt);

}  // namespace ridgedem::io
