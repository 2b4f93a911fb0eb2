// ridgedem/analysis/ridge_profile.hpp — ridge geometry from profiles: keel depth D, width W, mean profiles.
//
// Muchow & Polojärvi (2024) §3.1, Figs. 4–5: the rigid-floe thickness is subtracted from the entire profile;
// D = deepest keel point (rigid-floe thickness subtracted); W = extent of the rubble deeper than 2h;
// D* = D/h, W* = W/h; mean profiles are averaged over the profile lines and the repeats after centring each on
// its deepest keel point, with the standard deviation shown as a band.
// Definitions used here (the paper gives them in words only):
//   keel depth  d(x) = −bottom(x) − t_r   [m] (depth below still water, z = 0, minus the rigid-floe thickness t_r;
//                                           bins without ice count as d = −t_r)
//   D = max_x d(x); x_D = the first bin where it is attained
//   W = length of the connected stretch around x_D where d(x) > 2h, its ends found by linear interpolation
//       between bin centres (exact for a piecewise-linear keel whose kinks are not inside the crossing bins);
//       a stretch that reaches the end of the profile ends at the last bin centre.
// Line values are averaged over the lines of one snapshot and over repeats (sample std over lines × repeats).
#pragma once
#include <vector>

#include "analysis/records.hpp"

namespace ridgedem::analysis {

struct ProfileOptions {
  double h = 0;                ///< deformable ice thickness [m] (> 0)
  double rigid_thickness = 0;  ///< t_r subtracted from the whole profile [m]
  double depth_factor = 2.0;   ///< W counts rubble deeper than depth_factor · h [-] (paper: 2)
};

struct LineGeometry {
  double D = 0;         ///< keel depth [m]
  double x_deepest = 0; ///< x of the deepest point [m]
  double W = 0;         ///< width of the rubble deeper than depth_factor·h [m]
  double x_left = 0, x_right = 0;  ///< ends of that stretch [m]
};

/// d(x) = −bottom − t_r per bin [m] (NaN bottom → −t_r).
std::vector<double> keel_depth(const std::vector<double>& bottom, double rigid_thickness);
/// D and W of one line from its x bins and keel depth d (both nb).
LineGeometry line_geometry(const std::vector<double>& x, const std::vector<double>& depth, double threshold);

struct KeelSize {
  double delta = 0;         ///< [m] (mean over the snapshots grouped)
  double D = 0, D_std = 0;  ///< [m]
  double W = 0, W_std = 0;  ///< [m]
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
