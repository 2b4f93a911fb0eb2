// `ridgedem export` — plain-text views of a result for plotting (series.csv, side/top views of a snapshot).
#include <iostream>

#include "cli/args.hpp"
#include "io/result_export.hpp"

namespace ridgedem::cli {
namespace {

int run_export(const std::vector<std::string>& argv) {
  Args args("export", argv, {}, {"--out", "--snapshot"});
  args.expect_positional(1, 1, "RESULT.h5");
  const auto out = args.value("--out");
  if (!out) throw UsageError("export: missing --out DIR");
  long snap = -1;
  if (auto s = args.value("--snapshot")) {
    try {
      snap = std::stol(*s);
    } catch (...) {
      throw UsageError("export: --snapshot expects an integer, got '" + *s + "'");
    }
  }
  const auto sum = io::export_result(args.positional()[0], *out, snap);
  std::cout << "export: " << sum.series_rows << " series rows × " << sum.series_columns << " columns; snapshot "
            << sum.snapshot << " of " << sum.snapshots << " (t = " << sum.snapshot_time << " s), " << sum.bodies
            << " bodies (" << sum.fixed_bodies << " fixed) -> " << *out << "\n";
  return kExitOk;
}

CommandRegistrar reg{Command{"export", "write series.csv and side/top views of a snapshot for plotting",
                             "usage: ridgedem export RESULT.h5 --out DIR [--snapshot K]\n\n"
                             "Writes DIR/series.csv (every /series column) and DIR/side.dat, top.dat, side_fixed.dat,\n"
                             "top_fixed.dat: the face polygons of snapshot K (default: the last) projected on the x-z\n"
                             "and x-y planes, fixed bodies apart (gnuplot: with filledcurves closed).",
                             60, run_export}};

}  // namespace
}  // namespace ridgedem::cli
