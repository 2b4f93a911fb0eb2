// ridgedem/core/force_term.hpp — the interface every force module implements (bonds, contact, hydro, ...).
//
// The integrator owns a list of ForceTerms and, once per step, zeroes the accumulators and calls
// accumulate() on each, in a fixed order. A ForceTerm must:
//   * read positions x^n, q^n and the lagged velocities v^{n-1/2}, omega^{n-1/2} (standard explicit DEM),
//   * ADD its forces/torques (about each centroid, world frame) into state.force / state.torque,
//   * be deterministic for a fixed thread count (no atomics on floating point sums: compute per-interaction
//     results in parallel, then gather per particle in a fixed order),
//   * allocate nothing per step after its first steps (capacity may grow, amortised, as contacts appear),
//   * never print or read files.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/energy_ledger.hpp"
#include "core/particle_state.hpp"
#include "core/particle_owners.hpp"

namespace ridgedem {

struct ForceContext {
  double time = 0.0;      ///< t^n [s]
  double dt = 0.0;        ///< step [s]
  std::int64_t step = 0;  ///< n
  /// The integrator's particle owners (core/particle_owners.hpp): per-particle loops take them so that each thread
  /// works on the same particles in every loop; null (tests, tools) means an even split. Never changes results.
  const ParticleOwners* owners = nullptr;
};

/// A mode that limits the explicit step: angular frequency omega [rad/s] and damping ratio zeta of that mode.
/// The central-difference limit for a damped mode is dt_crit = (2/omega)(sqrt(1+zeta^2) - zeta).
struct StabilityHint {
  double omega = 0.0;
  double zeta = 0.0;
  std::string where;  ///< human-readable origin ("beam 12 axial", "contact stiffness", ...)
  /// The mode belongs to the term's linearisation (ForceTerm::add_linearisation): the spectral estimate of the
  /// assembled system replaces this hint, which stays as the bound (integrate/stable_step.hpp). A hint for a mode
  /// the linearisation cannot see (a contact that has not opened yet) leaves this false and is always used.
  bool covered = false;
};

/// The linearised stiffness K = -d(force, torque)/d(x, theta) and damping C = -d(force, torque)/d(v, omega) of the
/// force terms about a state, as 12x12 blocks coupling two particles (world frame, dofs: x_i, theta_i, x_j, theta_j;
/// i == j for a one-particle term: only the upper-left 6x6 block counts). The material part only: the geometric
/// stiffness of the prestress is left out (small for ice at rest; the guard and the ledger are the backstop).
/// Used for the spectral stable-step estimate (integrate/spectral_step.hpp, lib/MODEL.md §6.2).
struct Linearisation {
  struct Block {
    std::int32_t i = -1, j = -1;
    Eigen::Matrix<double, 12, 12> K = Eigen::Matrix<double, 12, 12>::Zero();
    Eigen::Matrix<double, 12, 12> C = Eigen::Matrix<double, 12, 12>::Zero();
  };
  std::vector<Block> blocks;
  std::vector<std::uint8_t> origin;  ///< per block: index of the term that added it (for "where")
};

class ForceTerm {
 public:
  virtual ~ForceTerm() = default;
  virtual std::string name() const = 0;
  virtual void accumulate(const ForceContext& ctx, ParticleState& state) = 0;
  /// Adds this term's stored and dissipated energies to the ledger (cumulative since t = 0).
  virtual void add_to_ledger(EnergyLedger& ledger) const = 0;
  /// The most restrictive mode this term introduces (omega = 0 if none).
  virtual StabilityHint stability(const ParticleState& state) const { return {}; }
  /// Appends this term's linearisation about `state` (see Linearisation); a term without one adds nothing.
  virtual void add_linearisation(const ParticleState& state, Linearisation& out) const {}
  /// Opaque history for exact restarts (checkpoints): everything the term keeps between steps beyond the
  /// particle state (contact springs, damage, cumulative dissipation). Empty for a stateless term.
  /// restore_history(save_history()) on a freshly built term must continue bit for bit.
  virtual std::vector<std::uint8_t> save_history() const { return {}; }
  virtual void restore_history(const std::vector<std::uint8_t>& blob) {}
  /// Called once after restore_history with the restored state (x^n, q^n, v^{n−½}, omega^{n−½}): a term rebuilds
  /// here what follows from that state (and so need not be stored), bit for bit as its last accumulate left it.
  virtual void restored(const ParticleState& state) {}
  /// Called when particles changed their Motion (Simulation::release sets kinematic ones free), before the next
  /// accumulate: a term that caches per-motion decisions (the broad phase leaves out pairs of two prescribed
  /// bodies) refreshes them here.
  virtual void motion_changed(const ParticleState& state) {}

  /// Mid-step damping (run.damping_velocity = "midpoint", lib/MODEL.md §6.5): true if this term's last accumulate()
  /// holds velocity-linear (damping) forces f_d = −C(x^n) v that the integrator should evaluate at the mid-step
  /// velocity v^{n−½} + ½ Δv instead of the lagged v^{n−½}. The term's accumulate() still uses the lagged velocity;
  /// the integrator adds ½ times add_damping_product(Δv) to the forces, with Δv solved for (Simulation::step).
  virtual bool midpoint_damping() const { return false; }
  /// Adds −C(x^n) (du, dw) to (f, m), per particle: the term's damping loads for the velocity field (du, dw), with
  /// the frames and coefficients of its last accumulate() (linear in (du, dw); the caller passes zero for
  /// prescribed particles). Deterministic for any thread split, like accumulate(). Only called when
  /// midpoint_damping() is true.
  virtual void add_damping_product(const ForceContext& ctx, const std::vector<Vec3>& du, const std::vector<Vec3>& dw,
                                   std::vector<Vec3>& f, std::vector<Vec3>& m) {}
  /// The particles add_damping_product() writes to (ascending, from the last accumulate()): the solve runs over
  /// these alone (a kinematic far field is most of a floe's cells and takes no part).
  virtual const std::vector<std::int32_t>& damping_particles() const {
    static const std::vector<std::int32_t> none;
    return none;
  }
};

}  // namespace ridgedem
