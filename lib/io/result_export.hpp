// ridgedem/io/result_export.hpp — plain-text views of a result file for plotting (gnuplot) and inspection.
//
//   * series.csv: every /series column (header "name [unit]");
//   * side.dat / top.dat (+ side_fixed.dat / top_fixed.dat): the faces of every body at one snapshot, projected
//     on the x–z plane (faces whose outward normal points to −y, i.e. towards a viewer at −y) or on the x–y plane
//     (faces pointing up), one polygon per block separated by blank lines ("with filledcurves closed" in gnuplot).
//     Bodies that did not move between the first and the chosen snapshot (fixed bodies: rigid and side floes) go to
//     the *_fixed files so that they can be coloured apart.
#pragma once
#include <string>

namespace ridgedem::io {

struct ExportSummary {
  std::size_t series_rows = 0, series_columns = 0;
  std::size_t snapshot = 0, snapshots = 0;
  double snapshot_time = 0.0;
  std::size_t bodies = 0, fixed_bodies = 0;
};

/// Writes series.csv and the four view files into out_dir (created if needed). snapshot < 0: the last one.
/// Throws Error naming the file and the missing group on a result without /series or /snapshots vertices.
ExportSummary export_result(const std::string& result_path, const std::string& out_dir, long snapshot = -1);

}  // namespace ridgedem::io
