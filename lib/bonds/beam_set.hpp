// ridgedem/bonds/beam_set.hpp — all beams of a scene as one ForceTerm: co-rotational Timoshenko forces with
// viscous damping, mixed-mode failure on the elastic trial forces, cohesive softening, the failure log, the
// energy accounts and the bond states the contact module reads. Model: MODEL.md §2–3, coupling §1.2 item 7.
// Beams are evaluated in parallel into their own slots and gathered per particle in ascending beam id, so the
// result is bit-identical for a fixed thread count. Nothing is allocated per step except failure events.
// With BeamSetOptions::freeze_prescribed, a beam whose two particles are both prescribed and translate together
// without rotation (the kinematic pusher strip and far field of a ridging floe, fixed bodies) is frozen: its deformation cannot change, its forces would
// only be reactions inside a prescribed body, so it is skipped (zero loads, no damping, no failure check) and keeps
// the stored energy of its last evaluation (MODEL.md §2.6).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bonds/beam.hpp"
#include "bonds/beam_damping.hpp"
#include "bonds/failure_criterion.hpp"
#include "bonds/softening_law.hpp"
#include "core/adaptive_split.hpp"
#include "core/force_term.hpp"

namespace ridgedem::bonds {

/// Model choices by registry key, with their parameters.
struct BeamSetOptions {
  std::string damping = "stiffness_proportional";
  ParameterMap damping_params{};  ///< e.g. {"zeta", 0.75}
  std::string criterion = "schreyer_parabola";
  ParameterMap criterion_params{};
  std::string softening = "linear_cohesive";
  ParameterMap softening_params{};
  /// Skip beams whose two particles are prescribed and translate together (see the file comment). Only for
  /// scenes that move prescribed particles by their velocities alone (the ridging scene); a driver that moves
  /// prescribed particles by hand (quasi-static tests, dynamic relaxation) must leave it off.
  bool freeze_prescribed = false;
  /// Mid-step damping (run.damping_velocity = "midpoint", lib/MODEL.md §6.5): the integrator evaluates the damping
  /// forces at the mid-step velocities through add_damping_product(); the stable-step hints and the linearisation
  /// then leave the beams' damping out (it no longer shortens the explicit step).
  bool midpoint_damping = false;
};

enum class BondEventKind : std::uint8_t { softening_onset = 0, broken = 1 };
/// Failure mode from the shares of s: tension if the tension share >= 0.9, shear if the shear share >= 0.9.
enum class FailureMode : std::uint8_t { tension = 0, shear = 1, mixed = 2 };
const char* to_string(FailureMode m);
const char* to_string(BondEventKind k);

struct BondEvent {
  double time = 0.0;            ///< [s]
  std::int64_t step = 0;
  std::int32_t beam = -1, i = -1, j = -1;
  BondEventKind kind = BondEventKind::softening_onset;
  FailureMode mode = FailureMode::mixed;  ///< at onset (repeated in the broken event)
  double tension_share = 0.0, shear_share = 0.0;
  Vec3 position = Vec3::Zero();  ///< current face centroid (moves with particle i) [m]
};

class BeamSet final : public ForceTerm {
 public:
  /// Takes the beams (from make_beam), configures damping and softening parameters from `state` (masses and
  /// inertias as they are now). Throws InputError for an unknown model key or unusable parameters.
  BeamSet(std::vector<Beam> beams, const ParticleState& state, const BeamSetOptions& options = {});

  std::string name() const override { return "beams"; }
  void accumulate(const ForceContext& ctx, ParticleState& state) override;
  void add_to_ledger(EnergyLedger& ledger) const override;
  /// The most restrictive two-particle mode over all unbroken beams, with its own damping ratio
  /// zeta_k = beta omega_k / 2 and the damped limit (2/omega)(sqrt(1+zeta^2) - zeta). It is a per-beam estimate:
  /// a particle with d beams can have a lattice mode up to ~sqrt(d) times faster (MODEL.md §6), so integrators
  /// should keep a safety factor or measure omega_max of the lattice.
  StabilityHint stability(const ParticleState& state) const override;
  /// Each unbroken beam's (1 - D) K and (1 - D) C (stiffness-proportional per mode group) rotated into its current
  /// triad: the exact linear Timoshenko stiffness of the lattice about the current configuration.
  void add_linearisation(const ParticleState& state, Linearisation& out) const override;

  /// Exact-restart history (checkpoints): per-beam kappa, D and state, the cumulative damping and fracture
  /// dissipation, onset shares and the failure log. restore_history throws Error on a blob of another beam count.
  /// The per-beam stored energies are kept too (a frozen beam's — see below — is not a function of the state); the
  /// previous step's damping forces are not: restored() recomputes them from the state the last accumulate() saw
  /// (functions of x^n, q^n, v^{n−½}, omega^{n−½} and D). A blob of an earlier build without the stored
  /// energies is accepted: restored() then recomputes them too.
  std::vector<std::uint8_t> save_history() const override;
  void restore_history(const std::vector<std::uint8_t>& blob) override;
  void restored(const ParticleState& state) override;
  bool midpoint_damping() const override { return midpoint_ && damping_on_; }
  void add_damping_product(const ForceContext& ctx, const std::vector<Vec3>& du, const std::vector<Vec3>& dw,
                           std::vector<Vec3>& f, std::vector<Vec3>& m) override;
  const std::vector<std::int32_t>& damping_particles() const override { return dparticles_; }

  std::size_t size() const { return beams_.size(); }
  const std::vector<Beam>& beams() const { return beams_; }
  const Beam& beam(std::size_t b) const { return beams_[b]; }
  BondState state(std::size_t b) const { return beams_[b].state; }
  /// The loads of beam b on its particles at the last accumulate() (zero once broken).
  const EndLoads& loads(std::size_t b) const { return loads_[b]; }
  const std::vector<BondEvent>& events() const { return events_; }
  /// True if an intact beam joins i and j (contact between them is then excluded).
  bool excludes_contact(std::int32_t i, std::int32_t j) const;
  /// Beams of particle p, ascending: entries are 2*beam + side (side 0: node 1, side 1: node 2).
  const std::int32_t* incidence_begin(std::int32_t p) const { return inc_.data() + inc_off_[p]; }
  const std::int32_t* incidence_end(std::int32_t p) const { return inc_.data() + inc_off_[p + 1]; }

  /// Damping on/off (dynamic relaxation switches it off); the coefficients are kept.
  void set_damping_enabled(bool on) { damping_on_ = on; }
  bool damping_enabled() const { return damping_on_; }
  const FailureCriterion& criterion() const { return *criterion_; }
  const SofteningLaw& softening() const { return *softening_; }

  double elastic_energy() const;   ///< [J]
  double damping_energy() const;   ///< cumulative [J]
  double fracture_energy() const;  ///< cumulative [J]

 private:
  std::vector<Beam> beams_;
  std::unique_ptr<BeamDamping> damping_;
  std::unique_ptr<FailureCriterion> criterion_;
  std::unique_ptr<SofteningLaw> softening_;
  bool damping_on_ = true;
  std::size_t n_particles_ = 0;
  bool freeze_ = false;  ///< BeamSetOptions::freeze_prescribed
  bool midpoint_ = false;  ///< BeamSetOptions::midpoint_damping
  /// The damping of the beams as a linear map of velocities, kept by accumulate() for add_damping_product(): the
  /// element triad and 1/l of the last evaluation and (1 - D) beta_g K_g per natural quantity (N, T, then the 2x2
  /// bending blocks as diagonal, off-diagonal: about e2, about e3).
  struct DampingSlot {
    lanes::V3<double> e1{}, e2{}, e3{};
    double il = 0.0;
    double c[6] = {0, 0, 0, 0, 0, 0};
  };
  /// Fills beam b's DampingSlot from its triad, 1/l and 1 - D (one() and two() of accumulate()).
  void keep_damping_slot(std::int64_t b, const lanes::V3<double>& e1, const lanes::V3<double>& e2,
                         const lanes::V3<double>& e3, double il, double keep);
  /// Sum of the per-beam loads[b] over particle p's beams, ascending, skipping the beams `skip` names.
  template <class Skip>
  void gather_ends(const std::vector<EndLoads>& loads, std::int32_t p, Skip skip, Vec3& f, Vec3& m) const {
    for (std::int32_t e = inc_off_[p]; e < inc_off_[p + 1]; ++e) {
      const std::int32_t code = inc_[e];
      if (skip(code >> 1)) continue;
      const EndLoads& L = loads[code >> 1];
      if (code & 1) {
        f += L.f2;
        m += L.m2;
      } else {
        f += L.f1;
        m += L.m1;
      }
    }
  }
  std::vector<DampingSlot> dslot_;
  std::vector<std::uint8_t> dlive_;  ///< 1: dslot_ holds the beam's damping of the last evaluation
  std::vector<EndLoads> dloads_;     ///< per-beam loads of the last add_damping_product()
  std::vector<std::uint8_t> dtouch_;  ///< per particle: 1 if one of its beams has a damping slot (dlive_)
  std::vector<std::int32_t> dparticles_;  ///< the particles with dtouch_, ascending
  std::vector<std::int32_t> inc_off_, inc_;
  // Per-beam slots written by the parallel loop.
  std::vector<EndLoads> loads_;
  std::vector<double> stored_, damp_, frac_;
  std::vector<std::uint8_t> flag_;
  std::vector<Vec2> onset_shares_;
  bool stored_restored_ = false;  ///< restore_history() read stored_ (restored() keeps it)
  std::vector<NaturalForces> fd_prev_;  ///< (1 - D) damping natural forces of the previous step
  std::vector<std::array<std::int32_t, 2>> ends_;  ///< (i, j) of each beam, compact for the per-step frozen test
  std::vector<std::uint8_t> frozen_;    ///< 1: frozen at the last evaluation, its loads_ and fd_prev_ zeroed
  std::vector<Vec2> inv_strength_;      ///< 1/sigma_f, 1/tau_f per beam (the stress ratios multiply by them)
  std::vector<BondEvent> events_;
  // The beam pairs (2m, 2m + 1) per thread (core/thread_blocks.hpp): contiguous runs balanced by the beams still
  // evaluated (broken and frozen ones cost almost nothing), re-cut when the integrator's owners change (a release)
  // and every kRebalanceCalls evaluations (beams break). Beams are sorted by their first particle (floe builder) and
  // cells numbered along the floe, so a run is a stretch of floe, next to the particles its thread owns. Scheduling
  // only: results do not depend on it.
  static constexpr std::int64_t kRebalanceCalls = 512;
  std::uint64_t owners_seen_ = 0;
  std::int64_t calls_since_balance_ = 0;
  ThreadBlocks pair_blocks_;
  AdaptiveSplit pair_split_;  ///< the beam pairs' cuts, from pair_blocks_ by measured time (scheduling only)
  static constexpr std::size_t kFlagStride = 64;  ///< bytes between two threads' event flags
  std::vector<std::uint8_t> thread_event_;
  const ThreadBlocks* beam_pair_blocks(const ParticleState& s, const ParticleOwners* owners);
};

}  // namespace ridgedem::bonds
