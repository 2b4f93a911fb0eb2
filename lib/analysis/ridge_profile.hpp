// ridgedem/analysis/ridge_profile.hpp — ridge geometry from profiles: keel depth D, width W, mean profiles.
//
// Muchow & Polojärvi (2024) §3.1, Figs. 4–5: the rigid-floe thickness is subtracted from the entire profile;
// D = deepest keel point (rigid-floe thickness subtracted); W = extent of the rubble deeper than 2h;
// D* = D/h, W* = W/h; mean profiles are averaged over the profile lines and the repeats after centring each on
// its deepest keel point, with the standard deviation shown as a band.
// D and W are defined once, in scene/keel_geometry.hpp (the probe that records them during a run uses the same
// functions): per line the deepest keel point d = z_w − bottom − t_r and the interpolated connected width deeper
// than 2h around it; D and W of a snapshot are the means over its lines. Here line values are averaged over the
// lines of the snapshots grouped (repeats; the same as the mean of the snapshots' D when each has the same number
// of lines), with the sample std over lines × repeats.
#pragma once
#include <vector>

#include "analysis/records.hpp"
#include "scene/keel_geometry.hpp"

namespace ridgedem::analysis {

struct ProfileOptions {
  double h = 0;                ///< deformable ice thickness [m] (> 0)
  double rigid_thickness = 0;  ///< t_r subtracted from the whole profile [m]
  double depth_factor = 2.0;   ///< W counts rubble deeper than depth_factor · h [-] (paper: 2)
  double water_level = 0;      ///< still-water level z_w the depth is measured from [m] (every shipped case: 0)
};

/// D and W of one line (scene/keel_geometry.hpp).
using LineGeometry = scene::KeelLine;

/// d(x) = z_w − bottom − t_r per bin [m] (NaN bottom → −t_r); scene::keel_depth.
inline std::vector<double> keel_depth(const std::vector<double>& bottom, double rigid_thickness,
                                      double water_level = 0.0) {
  return scene::keel_depth(bottom, water_level, rigid_thickness);
}
/// D and W of one line from its x bins and keel depth d (both nb); scene::keel_line.
inline LineGeometry line_geometry(const std::vector<double>& x, const std::vector<double>& depth, double threshold) {
  return scene::keel_line(x, depth, threshold);
}

struct KeelSize {
  double delta = 0;         ///< [m] (mean over the snapshots grouped)
  double D = 0, D_std = 0;  ///< mean over lines × repeats of the line's D, and its std [m]
  double W = 0, W_std = 0;  ///< [m]
  double D_max = 0;         ///< the deepest line's D over the snapshots grouped [m]
  double D_star = 0, D_star_std = 0, W_star = 0, W_star_std = 0;  ///< normalised by h [-]
  int lines = 0;            ///< lines × repeats averaged
};
/// D, W (and D*, W*) over all lines of the given snapshots (one δ, several repeats).
KeelSize keel_size(const std::vector<const ProfileSnapshot*>& snaps, const ProfileOptions& opt);
/// Keel size against δ for a set of runs: snapshot k of every run is grouped with snapshot k of the others.
std::vector<KeelSize> keel_evolution(const std::vector<RunRecord>& runs, const ProfileOptions& opt);

struct MeanProfile {
  std::vector<double> xc;          ///< x − x_deepest on a uniform grid containing 0 [m]
  std::vector<double> depth, depth_std;  ///< mean keel depth d and its std [m]
  std::vector<double> top, top_std;      ///< mean top surface minus nothing (sail, z) and its std [m]
  std::vector<int> count;          ///< lines contributing per grid point
};
/// Mean profile over all lines of the snapshots, each line centred on its deepest keel point. Grid step = the
/// first snapshot's bin spacing. Throws InputError for snapshots without lines or bins.
MeanProfile mean_profile(const std::vector<const ProfileSnapshot*>& snaps, const ProfileOptions& opt);

}  // namespace ridgedem::analysis
