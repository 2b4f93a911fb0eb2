// ridgedem/scene/keel_geometry.hpp — the one definition of the keel depth D and width W of a ridge (paper §3.1),
// used by the probe that records them (scene/ridge_probe) and by the analysis that reports them
// (analysis/ridge_profile). Pure functions of a binned profile; no particles, no I/O.
//
// Muchow & Polojärvi (2024) §3.1: "D was defined based on the deepest point of the keel with the thickness of the
// rigid floe subtracted from it. W was defined based on the depth of rubble with D > 2h"; profiles are measured
// along three equally spaced lines along the ridge. Per line (x bins, lowest ice bottom per bin):
//   keel depth  d(x) = z_w − bottom(x) − t_r   [m] (below still water z_w, minus the rigid-floe thickness t_r;
//               a bin without ice counts as bottom = z_w, i.e. d = −t_r)
//   D_line = max_x d(x); x_D = the first bin where it is attained
//   W_line = length of the connected stretch around x_D where d(x) > 2h, its ends found by linear interpolation
//            between bin centres; a stretch that reaches the end of the profile ends at the last bin centre.
// Over the lines [I: the paper does not say whether D is the mean or the maximum over its three lines; we take the
// mean, as its Fig. 4–5 average profiles and the experiments' three measured profiles]:
//   D = mean over lines of D_line,  W = mean over lines of W_line;  D_max = max over lines of D_line (kept as a
//   named extra, never called D).
#pragma once
#include <vector>

namespace ridgedem::scene {

/// D and W of one profile line.
struct KeelLine {
  double D = 0;                    ///< deepest keel depth d [m]
  double x_deepest = 0;            ///< x of the deepest bin [m]
  double W = 0;                    ///< width of the connected rubble deeper than the threshold [m]
  double x_left = 0, x_right = 0;  ///< ends of that stretch [m]
};

/// D and W of a profile (all its lines).
struct KeelGeometry {
  double D = 0;      ///< mean over lines of the line's D [m]
  double W = 0;      ///< mean over lines of the line's W [m]
  double D_max = 0;  ///< max over lines of the line's D [m]
  std::vector<KeelLine> lines;
};

/// d(x) = z_w − bottom − t_r per bin [m]; a NaN bottom (no ice in the bin) gives −t_r.
std::vector<double> keel_depth(const std::vector<double>& bottom, double water_level, double rigid_thickness);

/// D and W of one line from its bin centres x and keel depth d (same size ≥ 1); `threshold` = 2h [m].
KeelLine keel_line(const std::vector<double>& x, const std::vector<double>& depth, double threshold);

/// D, W, D_max of a profile: x bin centres (nb), bottom per line (lines × nb, NaN = no ice) [m]; h the ice
/// thickness, W counting rubble deeper than depth_factor · h (paper: 2). Needs at least one line.
KeelGeometry keel_geometry(const std::vector<double>& x, const std::vector<std::vector<double>>& bottom,
                           double water_level, double rigid_thickness, double h, double depth_factor = 2.0);

}  // namespace ridgedem::scene
