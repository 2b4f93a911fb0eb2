// ridgedem/hydro/buoyancy.hpp — hydrostatic buoyancy of world-posed convex particles (model.md §5).
//
// Model: each free particle's world-posed polyhedron is clipped at the still-water plane z = z_w
// (geometry::clip_by_plane). With submerged volume V_s and centre of buoyancy c_b,
//   F_b = rho_w g V_s e_z  applied at c_b  =>  torque about the centroid x: (c_b − x) × F_b.
// This is Archimedes' principle; it is exact for flat still water at any position and tilt (no waterplane
// linearisation). The force is the negative gradient of the hydrostatic potential
//   U_b = rho_w g ∫_{V_s} (z_w − z) dV = rho_w g V_s (z_w − c_b,z)   [J], U_b >= 0,
// (with respect to translation and rotation), which is reported as EnergyLedger::buoyancy_potential so that a
// floating body's kinetic + gravity + buoyancy energy is conserved up to the integrator's O(dt^2) error.
// Only Motion::free particles receive buoyancy (fixed and kinematic bodies are rigid boundaries).
// Fully submerged particles skip the clip (V_s = V, c_b = x); fully dry ones are skipped (both decided by the
// posed AABB). The others are cut in their body frame by hydro::part_below (submerged_part.hpp): the water plane
// is mapped to the body frame, faces wholly below use per-shape precomputed areas and centroids and only the
// faces the plane crosses are clipped — the same divergence-theorem result as geometry::clip_by_plane, which
// is kept for the one-off stability estimate.
// Stability: the heave mode of each body, omega^2 = rho_w g A_wp / m, with A_wp the current waterplane area
// (cut area) for a floating body and the xy-footprint of its world AABB (an upper bound on any horizontal
// section) otherwise.
// Parallel over particles; each particle writes only its own accumulator slot, so results are deterministic.
#pragma once
#include <vector>

#include "core/force_term.hpp"
#include "geometry/posed_shapes.hpp"
#include "hydro/submerged_part.hpp"
#include "hydro/water.hpp"

namespace ridgedem::hydro {

class Buoyancy final : public ForceTerm {
 public:
  /// `shapes` and `state` must outlive this term; the shapes must be posed at the state's current x, q before
  /// accumulate() and add_to_ledger(). `state` is read by add_to_ledger() (which particles are free).
  /// g > 0 is the gravitational acceleration [m s^-2].
  Buoyancy(const geometry::PosedShapes* shapes, const ParticleState* state, const WaterParams& water, double g);

  std::string name() const override { return "buoyancy"; }
  void accumulate(const ForceContext& ctx, ParticleState& state) override;
  /// Adds buoyancy_potential at the current pose (recomputed from the posed shapes: stateless, restart-safe).
  void add_to_ledger(EnergyLedger& ledger) const override;
  StabilityHint stability(const ParticleState& state) const override;

  /// Submerged volume [m^3] and centre of buoyancy [m] of particle i at its current posed shape (any motion).
  struct Submerged {
    double volume = 0.0;
    Vec3 centre = Vec3::Zero();
    double waterplane_area = 0.0;  ///< area of the section by the water plane [m^2]
  };
  Submerged submerged(std::size_t i) const;

  const WaterParams& water() const { return water_; }

 private:
  const geometry::PosedShapes* shapes_;
  const ParticleState* state_;
  WaterParams water_;
  double g_;
  mutable std::vector<ShapeFaces> faces_;  ///< cache: per shape-table entry, face areas/centroids and volume
  mutable std::vector<double> potential_;  ///< per-particle scratch for the deterministic ledger sum
  /// Fills faces_ when the shape table changed size (serially, before any parallel loop).
  void prepare() const;
  /// Submerged part of free particle i: volume, lever arm c_b − x (world) and waterplane area.
  Submerged part(const ParticleState& state, std::size_t i, Vec3& lever) const;
};

}  // namespace ridgedem::hydro
