// ridgedem/hydro/drag.hpp — face-based quadratic water drag on the wetted surface (model.md §5).
//
// Model [I, model.md §5]: every exposed face f of a free particle, on its part below the still-water plane
// z = z_w, feels the quadratic pressure drag of the local normal velocity u_n(r) = (v + omega × (r − x)) · n_f
// where that face advances into the water (u_n > 0):
//   F_f = −½ rho_w C_d n_f ∫ (u_n)_+² dA,   torque  −½ rho_w C_d (∫ (u_n)_+² (r − x) dA) × n_f.
// For pure translation u_n is constant on the face and this is model.md's F_f = −½ rho_w C_d A_f u_n² n_f with
// A_f the wetted area; summed over faces it is −½ rho_w C_d A_⊥ |v| v for motion along a face normal
// (A_⊥ = projected wetted area) and differs by a shape factor for oblique motion. The integral is evaluated
// exactly: u_n is linear on the (planar, convex) face, so the wetted face polygon is clipped at z = z_w and at
// u_n = 0, fanned into triangles and integrated with a degree-3 rule (Stroud T2:3-1; exact for u_n² and
// u_n² r). Sampling u_n only at the face centroid instead would give NO rotational drag for any body spinning
// about its centroid with face centroids moving tangentially (e.g. every box), so rotation is damped here only
// because the face integral is resolved.
// Velocities are the lagged half-step values v^{n−½}, omega^{n−½} (standard explicit DEM, model.md §6): the
// drag is then first order in dt in transients (a steady terminal velocity is exact).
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
