// ridgedem/integrate/simulation.hpp — explicit central-difference (leapfrog) integration of rigid bodies.
//
// Scheme (MODEL.md §6; Belytschko et al. 2000 §6.2 for translation; rotation: spatial angular momentum with
// an exponential-map quaternion update, cf. Omelyan 1998 Comput. Phys. 12, 97 and Simo & Wong 1991 IJNME 31):
// between steps the state holds x^n, q^n, the half-step velocities v^{n−½}, omega^{n−½} (state.v/omega), the
// spatial angular momentum l^{n−½} (integrator state) and the forces F^n, tau^n (state.force/torque) already
// evaluated at x^n, q^n with the lagged velocities. step() then does, for free particles,
//   v^{n+½} = v^{n−½} + dt F^n / m,                 x^{n+1} = x^n + dt v^{n+½},
//   l^{n+½} = l^{n−½} + dt tau^n,
//   omega^{n+½} = R^{n+½} J⁻¹ R^{n+½ T} l^{n+½},   R^{n+½} = exp(½ dt [omega^{n+½}]×) R^n   (fixed point,
//                 `rotation_iterations` passes started from omega^{n−½}),
//   q^{n+1} = exp(½ dt omega^{n+½}) ⊗ q^n  (unit quaternion of the rotation vector dt omega^{n+½}), renormalised;
// kinematic particles move with their prescribed v, omega (the same exp-map update), fixed ones not at all;
// then it re-poses the shapes and evaluates F^{n+1} (zero, gravity m g on free particles, then the terms in
// order: buoyancy, drag (if water.enabled), then System::terms), and where a term's midpoint_damping() is true
// corrects its damping in F^{n+1} from the lagged to the mid-step velocity (midpoint_damping(), MODEL.md §6.5;
// F^0 is not corrected: it is evaluated with the whole-step v^0). Second order in dt for translation and for
// torque-free rotation of an asymmetric body (verification/dynamics measures the order).
//
// Energies (ledger()) are at the current whole step t^n, from velocities synchronised to it:
//   v^n = ½ (v^{n−½} + v^{n+½}) with v^{n+½} = v^{n−½} + dt F^n/m  (F^n is known, so this is exact),
//   l^n = l^{n−½} + ½ dt tau^n,   omega^n = R^n J⁻¹ R^{nT} l^n,
//   kinetic = Σ_free ½ m |v^n|² + ½ l^n · omega^n,   gravity_potential = Σ_free −m g·x^n.
// work_in (kinematic bodies): over each step, −½ (F^n + F^{n+1}) · dt v − ½ (tau^n + tau^{n+1}) · dt omega
// (the work done BY the prescribed body on the rest: the force it receives is the reaction). Force terms
// should book their dissipation over [t^n, t^{n+1}] the same trapezoidal way for an O(dt²) balance.
//
// Initial velocities: by default state.v/omega given to the constructor are v^0, omega^0 (whole step) and are
// shifted to v^{−½} = v^0 − ½ dt F^0/m, l^{−½} = l^0 − ½ dt tau^0 (F^0 evaluated with v^0 as the lagged
// velocity); with initial_velocity_half_step they are taken as v^{−½}, omega^{−½}.
//
// Time step: the estimate treats the particles a System::controller may set free as free (the step of the scene
// after any release). One rule, choose_step(): dt_auto → dt = dt_safety × estimate (stable_step.hpp, at the initial
// state, as initial_stable_step() computes it without a Simulation); a given dt above the estimate throws
// InputError("run.dt", ...) naming both numbers unless allow_unstable.
//
// Restart: checkpoint() returns everything the integrator owns beyond the System (time, step, dt, l^{n−½},
// work_in, drag history, guard history). Re-creating the System exactly (state arrays including force/torque,
// which hold F^n) and calling the restart constructor continues bit-for-bit: it does NOT re-evaluate forces.
// Force terms in System::terms with histories must be restored by the caller before that.
// change_step(dt) after a restart continues with another step from then on (MODEL.md §6): the half-step
// velocities are re-centred on the new step from the whole-step ones (v^n = v^{n−½} + ½ dt_old F^n/m, then
// v^{n−½} = v^n − ½ dt_new F^n/m; l likewise), F^n is kept (its lagged-velocity part was evaluated at the old
// v^{n−½}: an O(dt) one-step kink in damping forces, no more).
//
// Released particles (motion_controller.hpp, release()): a kinematic particle set free between steps keeps its
// half-step velocities (v^{n−½} = its prescribed v: exact for a particle that moved with it) and gets l^{n−½} from
// its omega; F^n, evaluated while it was prescribed, gains what acts on free particles only — gravity and
// buoyancy at x^n (drag starts with the next evaluation: its lagged drag force is zero, one step of O(ρ C_d A v²)).
// Its energies (kinetic at t^n, gravity and buoyancy potential) enter the ledger at that instant: they are booked
// into work_in as energy the prescribed motion brought in, so the balance stays closed. Then every term's
// motion_changed() runs (the broad phase rebuilds: pairs of two prescribed bodies were left out).
//
// Instability: every guard.interval steps (and in check()) the InstabilityGuard runs; each passed check
// snapshots the state, the integrator checkpoint and the System terms' history blobs (last_good()); a failed
// check throws InstabilityError and the snapshot stays available.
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
  StepEstimate step_estimate = StepEstimate::spectral;  ///< which estimate is dt_crit (stable_step.hpp)
  bool initial_velocity_half_step = false;  ///< state.v/omega already hold v^{−½}, omega^{−½}
  int rotation_iterations = 3;      ///< fixed-point passes for R^{n+½} (>= 1; 2+ recommended)
  /// Conjugate-gradient iterations of the mid-step damping solve (used when a term's midpoint_damping() is true;
  /// run.damping_iterations, lib/MODEL.md §6.5; >= 1).
  int damping_iterations = 1;
  GuardParams guard;
};

/// The stable-step estimate that a Simulation constructed now from `system` would compute (shapes posed at the
/// prepared initial state, then buoyancy, drag and System::terms in evaluation order), without constructing
/// one. Poses system.shapes (the Simulation re-poses them to the same bits); leaves system.state unchanged.
StableStep initial_stable_step(System& system, StepEstimate method = StepEstimate::spectral);

/// The time-step rule: `dt` empty ("auto") gives dt_safety × estimate.dt_crit (InputError "run.dt" when nothing
/// limits the step); a given dt must be positive and, unless allow_unstable, at most the estimate (InputError
/// "run.dt" naming both numbers otherwise) [s].
double choose_step(const StableStep& estimate, std::optional<double> dt, double dt_safety, bool allow_unstable);

/// Integrator-owned state for exact restarts (the System holds the rest, including F^n in state.force).
struct SimulationCheckpoint {
  double time = 0.0;                   ///< t^n [s]
  std::int64_t step = 0;               ///< n
  double dt = 0.0;                     ///< [s]
  std::vector<Vec3> angular_momentum;  ///< l^{n−½}, world frame, per particle [kg m^2 s^-1]
  double work_in = 0.0;                ///< cumulative [J]
  /// Dissipation of the mid-step damping correction (lib/MODEL.md §6.5), cumulative [J]; 0 with lagged damping.
  double midpoint_damping = 0.0;
  hydro::Drag::History drag;           ///< empty unless water.enabled
  std::deque<InstabilityGuard::Record> guard_history;
  /// Particles set free by release() since t = 0, in release order (the restart sets them free again).
  std::vector<std::int32_t> released;
};

/// A copy of the state at the last passed guard check: what a checkpoint written after an InstabilityError
/// must contain instead of the current (corrupted) data.
struct GoodState {
  ParticleState state;
  SimulationCheckpoint checkpoint;
  /// ForceTerm::save_history() of each System::terms entry (same order) at that check.
  std::vector<std::vector<std::uint8_t>> term_histories;
};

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

  /// Advances one step t^n -> t^{n+1} (see file comment). Throws InstabilityError from the guard.
  void step();
  /// Steps until time() >= t_end − dt/2 (whole steps).
  void run_until(double t_end);

  double time() const { return time_; }
  std::int64_t step_index() const { return step_; }
  double dt() const { return dt_; }
  const StableStep& stable_step() const { return stable_; }  ///< the estimate at construction
  /// The estimate at the current state (open contacts, damaged and broken beams), by params.step_estimate.
  StableStep current_stable_step() const;

  System& system() { return *sys_; }
  const System& system() const { return *sys_; }

  /// Energies at the current whole step t^n (see file comment). O(N); parallel-free, deterministic.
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

  /// Sets the kinematic particles `ids` free now (see file comment); throws Error for a particle that is not
  /// kinematic or has no positive mass and moments. The System's controller calls this from step().
  void release(const std::vector<std::int32_t>& ids);
  /// Particles released so far, in release order.
  const std::vector<std::int32_t>& released() const { return released_; }

  /// Continues with step `dt` from the current state on (see file comment); refreshes last_good(). Throws
  /// InputError("run.dt") for a non-positive or non-finite dt. The caller validates dt against the estimate.
  void change_step(double dt);

  /// The hydro terms built from environment.water (nullptr when water is disabled).
  const hydro::Buoyancy* buoyancy() const { return buoyancy_; }
  const hydro::Drag* drag() const { return drag_; }

  /// Which thread owns which particles in every per-particle loop (core/particle_owners.hpp): assigned by motion at
  /// the start, after each release and when the thread count changes. set_owners imposes another split (tests:
  /// results must not depend on it) until the next of those; it must fit the state and the current thread count.
  const ParticleOwners& owners() const { return owners_; }
  void set_owners(const ParticleOwners& owners);

  /// Zeroes the accumulators and evaluates gravity + all terms at the current x, q, v, omega (F at t^n).
  /// Exposed for tests; step() calls it. Updates histories of terms that keep them.
  void evaluate_forces();

 private:
  void init(const SimulationParams& params, const SimulationCheckpoint* restart);
  void run_guard();
  void pose_shapes();
  void refresh_owners();
  void midpoint_damping();
  void damping_product(const std::vector<Vec3>& du, const std::vector<Vec3>& dw, std::vector<Vec3>& f,
                       std::vector<Vec3>& m);

  std::unique_ptr<System> sys_;
  SimulationParams params_;
  double dt_ = 0.0, time_ = 0.0;
  std::int64_t step_ = 0;
  StableStep stable_;
  std::vector<Vec3> ell_;                     ///< l^{n−½}
  std::vector<Vec3> prev_force_, prev_torque_;  ///< F^n of kinematic particles during a step
  std::vector<double> work_share_;              ///< each kinematic particle's work over the step (summed in order)
  ParticleOwners owners_;  ///< particles per thread, the same in every per-particle loop (core/particle_owners.hpp)
  double work_in_ = 0.0;
  std::vector<ForceTerm*> order_;             ///< evaluation order (hydro first, then System::terms)
  std::vector<std::unique_ptr<ForceTerm>> hydro_terms_;
  hydro::Buoyancy* buoyancy_ = nullptr;
  hydro::Drag* drag_ = nullptr;
  InstabilityGuard guard_;
  std::optional<GoodState> last_good_;
  std::vector<std::int32_t> released_, release_buf_;
  std::int64_t controller_interval_ = 1;  ///< steps between the controller's selections
  // Mid-step damping (lib/MODEL.md §6.5): the terms that take part, the solve's vectors (6 per particle: translation,
  // rotation) and the cumulative dissipation of the correction.
  std::vector<ForceTerm*> damped_;
  std::vector<Vec3> cg_uv_, cg_uw_, cg_pv_, cg_pw_, cg_rv_, cg_rw_, cg_zv_, cg_zw_, cg_luf_, cg_lum_, cg_lpf_, cg_lpm_;
  std::vector<double> cg_part_;
  std::vector<std::int32_t> cg_ids_, cg_scratch_;  ///< the union of the damped terms' particles (more than one term)
  double midpoint_dissipated_ = 0.0;
};

}  // namespace ridgedem::integrate
