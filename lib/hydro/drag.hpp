// ridgedem/hydro/drag.hpp — quadratic pressure drag on the wetted, exposed faces of free particles, integrated
// exactly over each face (so rotation is damped too), with lagged velocities and trapezoidal energy booking.
// Model: MODEL.md §5. `exposed` holds one face bit mask per particle (null or empty = every face exposed).
// History F_d^n, tau_d^n for checkpoints via history()/set_history(). Parallel over particles; deterministic.
#pragma once
#include <cstdint>
#include <vector>

#include "core/adaptive_split.hpp"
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
  AdaptiveSplit split_;  ///< the free particles' cuts (scheduling only)
  const geometry::PosedShapes* shapes_;
  WaterParams water_;
  const std::vector<std::uint32_t>* exposed_;
  History history_;
  std::vector<double> power_;  ///< per-particle scratch for the ordered dissipation sum
};

}  // namespace ridgedem::hydro
