// ridgedem/integrate/simulation.hpp — explicit central-difference (leapfrog) integration of rigid bodies:
// translation, rotation by spatial angular momentum with an exponential-map quaternion update, whole-step
// energies, the stable step, exact restarts and the instability guard. Model: MODEL.md §6.
#pragma once
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "core/energy_ledger.hpp"
#include "hydro/buoyancy.hpp"
#include "hydro/drag.hpp"
#include "integrate/instability_guard.hpp"
#include "integrate/stable_step.hpp"
#include "integrate/system.hpp"

namespace ridgedem::integrate {

struct SimulationParams {
  double dt = 0.0;                  ///< [s]; ignored when dt_auto
  bool dt_auto = false;             ///< dt = dt_safety × stable-step estimate
  double dt_safety = 0.8;           ///< factor on the estimate for dt_auto
  bool allow_unstable = false;      ///< accept a dt above the estimate
  bool initial_velocity_half_step = false;  ///< state.v/omega already hold v^{−½}, omega^{−½}
  int rotation_iterations = 3;      ///< fixed-point passes for R^{n+½} (>= 1; 2+ recommended)
  GuardParams guard;
};

/// Integrator-owned state for exact restarts (the System holds the rest, including F^n in state.force).
struct SimulationCheckpoint {
  double time = 0.0;                   ///< t^n [s]
  std::int64_t step = 0;               ///< n
  double dt = 0.0;                     ///< [s]
  std::vector<Vec3> angular_momentum;  ///< l^{n−½}, world frame, per particle [kg m^2 s^-1]
  double work_in = 0.0;                ///< cumulative [J]
  hydro::Drag::History drag;           ///< empty unless water.enabled
  std::deque<InstabilityGuard::Record> guard_history;
};

/// A copy of the state at the last passed guard check: what a checkpoint written after an InstabilityError
/// must contain instead of the current (corrupted) data.
struct GoodState {
  ParticleState state;
  SimulationCheckpoint checkpoint;
  /// ForceTerm::save_history() of each System::terms entry (same order) at that check.
  std::vector<std::vector<std::uint8_t>> term_histories;
};

/// Between steps the state holds x^n, q^n, the half-step velocities v^{n−½}, omega^{n−½}, the angular momentum
/// l^{n−½} (integrator state) and F^n, tau^n evaluated at x^n, q^n with the lagged velocities; step() advances
/// free particles, moves kinematic ones with their prescribed v, omega, re-poses the shapes and evaluates
/// F^{n+1}. Initial velocities are whole-step values unless initial_velocity_half_step. A given dt above the
/// estimate throws InputError("run.dt", ...) naming both numbers unless allow_unstable.
/// Restart: checkpoint() returns what the integrator owns beyond the System; re-creating the System exactly
/// (state arrays including force/torque, which hold F^n) and calling the restart constructor continues bit for
/// bit without re-evaluating forces (terms with histories must be restored by the caller before that).
/// Every passed guard check snapshots state, checkpoint and term histories (last_good()); a failed one throws.
/// work_in is booked with the trapezoidal rule; force terms should book their dissipation the same way.
class Simulation {
 public:
  /// Takes the system, chooses/validates dt, builds hydro terms, evaluates F^0 and sets the half-step velocities.
  Simulation(System&& system, const SimulationParams& params);
  /// Exact restart from a checkpoint: `system` must be the checkpointed System (state.force = F^n).
  Simulation(System&& system, const SimulationParams& params, const SimulationCheckpoint& restart);

  Simulation(Simulation&&) noexcept = default;
  Simulation& operator=(Simulation&&) noexcept = default;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances one step t^n -> t^{n+1} (class comment; MODEL.md §6). Throws InstabilityError from the guard.
  void step();
  /// Steps until time() >= t_end − dt/2 (whole steps).
  void run_until(double t_end);

  double time() const { return time_; }
  std::int64_t step_index() const { return step_; }
  double dt() const { return dt_; }
  const StableStep& stable_step() const { return stable_; }  ///< the estimate at construction

  System& system() { return *sys_; }
  const System& system() const { return *sys_; }

  /// Energies at the current whole step t^n from synchronised velocities (MODEL.md §6). O(N); deterministic.
  EnergyLedger ledger() const;
  /// Velocities synchronised to the current whole step (free: as in the ledger; kinematic: prescribed).
  Vec3 velocity(std::size_t i) const;
  Vec3 angular_velocity(std::size_t i) const;
  /// Spatial angular momentum at the current whole step, l^n [kg m^2 s^-1].
  Vec3 angular_momentum(std::size_t i) const;

  /// Runs the instability guard now (e.g. after the last step); throws InstabilityError.
  void check();
  /// The state at the last passed guard check (nullptr before the first).
  const GoodState* last_good() const { return last_good_ ? &*last_good_ : nullptr; }

  SimulationCheckpoint checkpoint() const;

  /// The hydro terms built from environment.water (nullptr when water is disabled).
  const hydro::Buoyancy* buoyancy() const { return buoyancy_; }
  const hydro::Drag* drag() const { return drag_; }

  /// Zeroes the accumulators and evaluates gravity + all terms at the current x, q, v, omega (F at t^n).
  /// Exposed for tests; step() calls it. Updates histories of terms that keep them.
  void evaluate_forces();

 private:
  void init(const SimulationParams& params, const SimulationCheckpoint* restart);
  void run_guard();
  void pose_shapes();

  std::unique_ptr<System> sys_;
  SimulationParams params_;
  double dt_ = 0.0, time_ = 0.0;
  std::int64_t step_ = 0;
  StableStep stable_;
  std::vector<Vec3> ell_;                     ///< l^{n−½}
  std::vector<Vec3> prev_force_, prev_torque_;  ///< F^n of kinematic particles during a step
  double work_in_ = 0.0;
  std::vector<ForceTerm*> order_;             ///< evaluation order (hydro first, then System::terms)
  std::vector<std::unique_ptr<ForceTerm>> hydro_terms_;
  hydro::Buoyancy* buoyancy_ = nullptr;
  hydro::Drag* drag_ = nullptr;
  InstabilityGuard guard_;
  std::optional<GoodState> last_good_;
};

}  // namespace ridgedem::integrate
