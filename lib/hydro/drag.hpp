// ridgedem/hydro/drag.hpp — face-based quadratic water drag on the wetted surface (model.md §5).
//
// Model [I, model.md §5]: for every exposed face f of a free particle, take the part of the face below the
// still-water plane z = z_w (area A_f, centroid r_f, outward unit normal n_f). With the face velocity
// v_f = v + omega × (r_f − x) and u_n = v_f · n_f, a face advancing into the water (u_n > 0) receives
//   F_f = −½ rho_w C_d A_f u_n² n_f,   torque (r_f − x) × F_f.
// Summed over faces this equals −½ rho_w C_d A_⊥ |v| v for translation along a face normal (A_⊥ = projected
// wetted area) and differs by a shape factor for oblique motion; rotation is damped automatically. The face
// velocity is sampled at the wetted-face centroid (exact for translation; a one-point rule for rotation).
// Velocities are the lagged half-step values v^{n−½}, omega^{n−½} (standard explicit DEM, model.md §6).
//
// Exposed faces: `exposed` (optional, not owned) holds one bit mask per particle, bit f set = face f of the
// particle's shape is exposed to water. Faces shared with an intact bonded neighbour are interior and get no
// drag; a null pointer or an empty vector means every face is exposed.
//
// Energy: the drag dissipation over the step [t^n, t^{n+1}] is booked at the evaluation at t^{n+1} with the
// trapezoidal rule  ΔD = −½ (F_d^n + F_d^{n+1}) · v^{n+½} dt − ½ (τ_d^n + τ_d^{n+1}) · omega^{n+½} dt, which
// matches the integrator's kinetic energy at whole steps to O(dt²). F_d^n, τ_d^n are this term's history
// (exposed for checkpoints via history()/set_history()).
// Only Motion::free particles feel drag. Parallel over particles; deterministic (serial ordered sums).
#pragma once
#include <cstdint>
#include <vector>

#include "core/force_term.hpp"
#include "geometry/posed_shapes.hpp"
#include "hydro/water.hpp"

namespace ridgedem::hydro {

class Drag final : public ForceTerm {
 public:
  /// State that must be checkpointed for an exact restart.
  struct History {
    std::vector<Vec3> force;   ///< drag force of the last evaluation, per particle [N]
    std::vector<Vec3> torque;  ///< drag torque of the last evaluation, per particle [N m]
    bool has_previous = false; ///< false before the first evaluation
    double dissipated = 0.0;   ///< cumulative dissipated energy [J]
  };

  /// `shapes` (posed before each accumulate) and `exposed` (may be null) must outlive this term.
  Drag(const geometry::PosedShapes* shapes, const WaterParams& water, const std::vector<std::uint32_t>* exposed);

  std::string name() const override { return "drag"; }
  void accumulate(const ForceContext& ctx, ParticleState& state) override;
  void add_to_ledger(EnergyLedger& ledger) const override { ledger.drag += history_.dissipated; }

  const History& history() const { return history_; }
  void set_history(const History& h) { history_ = h; }
  /// The History as an opaque blob (ForceTerm checkpoint interface); restore_history throws Error on a bad blob.
  std::vector<std::uint8_t> save_history() const override;
  void restore_history(const std::vector<std::uint8_t>& blob) override;

 private:
  const geometry::PosedShapes* shapes_;
  WaterParams water_;
  const std::vector<std::uint32_t>* exposed_;
  History history_;
  std::vector<double> power_;  ///< per-particle scratch for the ordered dissipation sum
};

}  // namespace ridgedem::hydro
