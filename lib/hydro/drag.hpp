// ridgedem/hydro/drag.hpp — quadratic pressure drag on the wetted, exposed faces of free particles, integrated
// exactly over each face (so rotation is damped too), with lagged velocities and trapezoidal energy booking.
// Model: MODEL.md §5. `exposed` holds one face bit mask per particle (null or empty = every face exposed).
// History F_d^n, tau_d^n for checkpoints via history()/set_history(). Parallel over particles; deterministic.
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

  /// Faces wholly wet and advancing everywhere are integrated in closed form from their body-frame area moments
  /// (on by default; off: every face through the clipped polygon, the reference the `buoyancy` rung compares with).
  void set_face_moments(bool on) { use_moments_ = on; }
  /// Faces integrated in closed form by the last accumulate() (diagnostics, the rung's check that it ran).
  std::size_t closed_form_faces() const { return closed_form_faces_; }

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
  /// Per body-shape face, in the body frame: area A, area centroid c, the largest vertex distance rho from c, and
  /// the second and third area moments about c, J = ∫ d dᵀ dA (xx, xy, xz, yy, yz, zz) and T = ∫ d ⊗ d ⊗ d dA (xxx,
  /// xxy, xxz, xyy, xyz, xzz, yyy, yyz, yzz, zzz), d = r − c. Built at the first accumulate().
  struct FaceMoments {
    Vec3 c = Vec3::Zero();
    double area = 0.0, rho = 0.0;
    double J[6] = {0, 0, 0, 0, 0, 0};
    double T[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  };
  std::vector<FaceMoments> moments_;
  std::vector<std::int32_t> moment_start_;  ///< per body shape: its first face in moments_ (size: shapes + 1)
  bool use_moments_ = true;
  std::vector<std::uint8_t> closed_;  ///< per-particle count of closed-form faces (summed in order)
  std::size_t closed_form_faces_ = 0;
  void build_moments();
};

}  // namespace ridgedem::hydro
