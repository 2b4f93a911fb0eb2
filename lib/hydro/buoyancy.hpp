// ridgedem/hydro/buoyancy.hpp — hydrostatic buoyancy of free convex particles: the posed body cut at the still
// water plane, F_b = rho_w g V_s e_z at the centre of buoyancy, its potential U_b for the ledger, and each
// body's heave mode for the stable step. Model: MODEL.md §5. Fully dry / submerged bodies skip the cut
// (posed AABB); the others are cut in the body frame (submerged_part.hpp). Parallel, deterministic.
#pragma once
#include <vector>

#include "core/adaptive_split.hpp"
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

  /// What buoyancy does to particle i at its current posed shape, as accumulate() adds it and add_to_ledger()
  /// counts it: force (0, 0, ρ_w g V_s), its torque about the centroid, potential ρ_w g V_s (z_w − z_B); `wet`
  /// false (all zero) when nothing is submerged. Used for a particle set free mid-step (Simulation::release).
  struct Load {
    bool wet = false;
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    double potential = 0.0;
  };
  Load load(std::size_t i) const;

  const WaterParams& water() const { return water_; }

 private:
  AdaptiveSplit split_;  ///< the free particles' cuts (scheduling only)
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
  Load load(const ParticleState& state, std::size_t i) const;
};

}  // namespace ridgedem::hydro
