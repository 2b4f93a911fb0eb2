// ridgedem/scene/ridge_probe.hpp — the measurements of the ridging experiment (paper §2.2, §3.1; MODEL.md §7.2–7.3).
//
//   * ridging force F = x-component of the contact force on the rigid floe (as in the paper); pusher force =
//     the x-force the kinematic strip must apply, −Σ_strip F_x (the quantity the experiments measured);
//   * pushed distance δ = v t;
//   * ridge profiles along three equally spaced lines across the ridge length (y = W/4, W/2, 3W/4 as in the
//     experiments), each line a band of half-width `band` (default d̄/2), binned in x with width `bin` (default
//     d̄/2): per bin the lowest bottom and highest top of any deformable-ice particle whose posed AABB meets the
//     band and the bin (AABB-based: exact for upright prisms, an envelope for tilted rubble);
//   * with the periodic lateral boundary a particle's box is compared with each line modulo W (particles are
//     not wrapped, so rubble that drifted across the seam is still seen by the lines);
//   * the rigid floe's thickness is removed from the entire profile as in the paper (§3.1): keel depth
//     d(x) = z_w − bottom(x) − t_r (so level ice in front of the ridge has a negative d);
//   * D, W (and D_max) from these lines by the one definition of scene/keel_geometry.hpp, which the analysis
//     (analysis/ridge_profile) uses too: D = mean over the lines of the deepest keel point, W = mean over the
//     lines of the connected width of rubble deeper than 2 h around it; D_max = the deepest line's D.
#pragma once
#include <array>
#include <vector>

#include "core/particle_state.hpp"
#include "geometry/posed_shapes.hpp"
#include "scene/ridging_setup.hpp"

namespace ridgedem::scene {

struct RidgeProfile {
  double delta = 0.0;                         ///< [m]
  std::vector<double> x;                      ///< bin centres [m]
  std::array<double, 3> line_y{};             ///< [m]
  std::array<std::vector<double>, 3> top;     ///< highest ice top per bin [m] (NaN = no ice)
  std::array<std::vector<double>, 3> bottom;  ///< lowest ice bottom per bin (raw z) [m] (NaN = none)
  double D = 0.0;      ///< keel depth, mean over lines, rigid thickness removed (negative before a keel forms) [m]
  double W = 0.0;      ///< keel width (depth > 2 h), mean over lines [m]
  double D_max = 0.0;  ///< keel depth of the deepest line [m]
};

class RidgeProbe {
 public:
  /// bin, band: <= 0 selects the defaults d̄/2. x_min..x_max: the profiled range (default: from 2 m of ice behind
  /// the rigid floe's front to its far end, expressed via the scene: [x_r − L_f/2, x_r + rigid_length]).
  explicit RidgeProbe(const RidgingScene& scene, double bin = 0.0, double band = 0.0);

  double delta(double time) const { return scene_.params.velocity * time; }
  double ridging_force(const ParticleState& s) const { return s.force[scene_.rigid].x(); }
  double pusher_force(const ParticleState& s) const;
  RidgeProfile profile(const ParticleState& s, const geometry::PosedShapes& shapes, double time) const;

 private:
  const RidgingScene& scene_;
  double bin_, band_, x0_, x1_;
  int nbins_;
};

}  // namespace ridgedem::scene
