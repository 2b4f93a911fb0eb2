// ridgedem/scene/ridging_setup.hpp — the ridging experiment of Muchow & Polojärvi (2024) §2.2 as a scene.
//
// Frame (MODEL.md §0): x = pushing direction, y = across the channel (ridge length L = floe width), z up, still
// water at z = z_w. Built from a few numbers (RidgingParams, every dimensional value explicit, SI):
//   * the deformable floe: a CVT-tessellated sheet x ∈ [0, L_f], y ∈ [0, W], thickness h, floating at its
//     hydrostatic level (z ∈ [z_w − ρ_i/ρ_w h, z_w + (1 − ρ_i/ρ_w) h]), uneven front edge at x = L_f (whole
//     cells, seeded profile), joined by beams; pushed at constant velocity v by a KINEMATIC REAR STRIP: the
//     cells whose centroid lies within `pusher_strip` of the rear edge move with v e_x and no rotation (MODEL.md
//     §7.1 default; it mimics the pusher plate of the experiments); every other cell starts with v e_x too, so
//     there is no start-up shock;
//   * the rigid floe: one FIXED convex polyhedron of thickness t_r (4 h, capped by a maximum in the case) at its
//     hydrostatic level, spanning the channel and the side floes, whose even front edge slopes DOWN AND AWAY from
//     the moving floe at `rigid_slope` from the horizontal (undercut ramp, MODEL.md §7.1: the top front corner at
//     x_r, the bottom front corner at x_r + t_r / tan(slope)), so incoming ice is driven down and under it;
//   * side floes (default): two FIXED boxes of thickness h at the same level along the channel, separated from
//     the deformable floe by the lateral gap (1 cm at lab scale);
//   * or, instead, PERIODIC boundaries along y (periodic_y, the case key `lateral = "periodic"`), the cheaper
//     alternative that models no more than the scene needs (issue 6): period W = floe width; the floe is a
//     y-periodic CVT (geometry/floe_tessellation.hpp periodic_y), the cells at the seam are joined by beams to
//     their neighbours' images at y ± W (bonds/beam.hpp Beam::offset), and contacts pair bodies by minimum image
//     (contact/broad_phase.hpp set_periodic_y): rubble that crosses y = 0 or y = W meets the ice on the other
//     side. Positions are never wrapped. There are no side floes; the rigid floe spans y ∈ [−W, 2W] (a margin of
//     one period each side, so every cell and every piece of rubble that drifts less than W across meets it
//     directly) and is the one body exempt from images (y-invariant), so each piece meets it exactly once.
//     Limits: rubble pieces must stay below W/2 across (inflated AABB; the broad phase refuses otherwise), and
//     the ridge probe's lines see the particles at their unwrapped y.
// The ridging force F is the x-component of the total contact force on the rigid floe (the only force a fixed
// body accumulates: gravity, buoyancy and drag act on free bodies only, and no beam touches it).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "bonds/beam_set.hpp"
#include "contact/contact_model.hpp"
#include "integrate/system.hpp"
#include "scene/bond_contact_coupling.hpp"
#include "scene/floe_builder.hpp"

namespace ridgedem::scene {

struct RidgingParams {
  // Deformable floe
  double h = 0.0;                 ///< ice thickness [m]
  double floe_length = 0.0;       ///< L_f [m]
  double floe_width = 0.0;        ///< W = ridge length L [m]
  double cell_size = 0.0;         ///< mean neighbour distance d̄ [m] (1.5 h at lab scale, h at full scale)
  std::uint64_t seed = 0;         ///< tessellation and front profile
  double front_amplitude = 0.0;   ///< max deviation of the uneven front [m] (0 = straight)
  double front_correlation = 0.0; ///< spacing of the front profile's random nodes [m]
  double lloyd_tol = 1e-3;        ///< [-], × d̄
  int lloyd_max_iter = 200;
  double lloyd_relaxation = 1.8;  ///< over-relaxation ω of the Lloyd moves (1 = plain Lloyd) [-]
  double ice_density = 0.0;       ///< rho_i [kg m^-3]
  bonds::BeamMaterial material;   ///< E, nu, sigma_f, tau_f, G_f
  bonds::BeamSetOptions beam_options;
  double velocity = 0.0;          ///< pushing speed v [m s^-1]
  double pusher_strip = 0.0;      ///< rear strip depth (kinematic cells: centroid x < this) [m]
  // Rigid floe
  double rigid_thickness = 0.0;   ///< t_r [m]
  double rigid_length = 0.0;      ///< horizontal extent from the top front corner [m]
  double rigid_slope_deg = 30.0;  ///< front-edge slope from the horizontal [deg]
  double initial_gap = 0.0;       ///< gap between the floe's furthest front point and the rigid floe's top corner [m]
  // Lateral boundary: side floes (default) or periodic along y (then side_floes must be false)
  bool periodic_y = false;        ///< periodic along y with period floe_width (see header)
  bool side_floes = true;
  double side_gap = 0.0;          ///< lateral gap [m]
  double side_width = 0.0;        ///< width of each side floe [m]
  // Environment (must equal the System's environment)
  double water_density = 0.0;     ///< rho_w [kg m^-3]
  double water_level = 0.0;       ///< z_w [m]
  // Contact
  contact::ContactParams contact;
};

/// Handles into the built scene (ids are particle ids; pointers point into System::terms).
struct RidgingScene {
  RidgingParams params;
  std::int32_t rigid = -1;
  std::vector<std::int32_t> side;     ///< side floes
  std::vector<std::int32_t> floe;     ///< every deformable cell (pusher strip included)
  std::vector<std::int32_t> pusher;   ///< the kinematic rear strip
  std::vector<std::uint8_t> is_ice;   ///< per particle: 1 = deformable ice (for profiles)
  double rigid_front_x = 0.0;         ///< x of the rigid floe's top front corner [m]
  double rigid_bottom_front_x = 0.0;  ///< x of its bottom front corner [m]
  double rigid_top = 0.0, rigid_bottom = 0.0;  ///< z range [m]
  bonds::BeamSet* beams = nullptr;
  contact::ContactModel* contact = nullptr;
  BondContactCoupling* coupling = nullptr;
  geometry::FloeTessellationStats tessellation;
  std::size_t n_beams = 0;
};

/// Validates the parameters (InputError naming the ridging.* key) and builds the scene into `sys` (which must
/// be empty). Adds the force terms beams → coupling → contact to sys.terms.
RidgingScene build_ridging(const RidgingParams& p, integrate::System& sys);

}  // namespace ridgedem::scene
