// ridgedem/contact/contact_model.hpp — the polyhedral contact ForceTerm: broad phase + narrow phase + history
// + force law (MODEL.md §4).
//
// Per step: (1) the broad phase updates its Verlet list (rebuild rule in broad_phase.hpp) and, on a rebuild, the
// history is merged with the new sorted candidates and the per-particle gather lists are rebuilt;
// (2) in parallel over candidate pairs (i < j): cheap AABB rejection on the current boxes, then
// geometry::overlap(world[i], world[j]) (or with j's periodic image when the broad phase is periodic,
// periodic_image.hpp) with the pair's hint, then evaluate_pair (pair_force.hpp) into a per-pair
// result — unless the pair holds an apart certificate that still holds (apart_certificate.hpp; a pair found apart
// gets one when it can), then it is skipped, exactly; (3) in parallel over particles, each particle sums its pairs' results in ascending pair order and
// adds them to state.force / state.torque (fixed, non-free bodies included: their sums are reaction forces).
// Each particle's sum has a fixed order, so the result is bit-identical for ANY thread count.
// (4) the dissipation increments are summed serially in pair order into the cumulative totals.
// The shapes are read from a geometry::PosedShapes owned by the System and posed at x^n before accumulate().
// Fixed/kinematic bodies use the same pipeline; their m* is that of the free partner.
#pragma once
#include <memory>
#include <vector>

#include "contact/body_travel.hpp"
#include "contact/broad_phase.hpp"
#include "contact/contact_history.hpp"
#include "contact/contact_params.hpp"
#include "contact/force_law.hpp"
#include "contact/pair_force.hpp"
#include "core/force_term.hpp"
#include "core/particle_owners.hpp"
#include "geometry/posed_shapes.hpp"

namespace ridgedem::contact {

class ContactModel final : public ForceTerm {
 public:
  /// `shapes` must outlive the model. Throws InputError on invalid params.
  ContactModel(geometry::PosedShapes& shapes, ContactParams params);

  std::string name() const override { return "contact"; }
  void accumulate(const ForceContext& ctx, ParticleState& state) override;
  /// Adds contact_elastic (stored now) and the cumulative contact_viscous, contact_plastic, contact_friction.
  void add_to_ledger(EnergyLedger& ledger) const override;
  /// Largest sqrt(k_n / m*) over the touching contacts (k_n = law stiffness, e.g. k_V A_c^2/A_ref), with zeta_c;
  /// before any contact: k_V A_ref (potential law, A_c = A_ref) or k_V sqrt(A_min) on the smallest free mass.
  StabilityHint stability(const ParticleState& state) const override;
  /// Each touching pair as a normal spring k_n and a tangential one alpha_t k_n between the two centroids, along
  /// the chord (the contact point's lever arms are not kept; MODEL.md §6.2), with the normal damping c_n.
  void add_linearisation(const ParticleState& state, Linearisation& out) const override;
  /// Checkpoint: the contact records (V_p, f_t, A_ref, hints, last evaluation, per-contact energies) and the
  /// cumulative dissipation totals. restore_history() on a freshly built model (same shapes, params, particle
  /// count) makes the next accumulate() rebuild the broad phase and the gather lists from the current state:
  /// the new Verlet list may differ from the uninterrupted run's (it is built at x^n instead of an earlier
  /// x^0), but both are supersets of the touching pairs, the records of every pair that can touch are carried
  /// over, and a non-touching candidate contributes exact zeros, so forces, positions and energies continue
  /// bit for bit (verification/contact/test_restart.cpp). Throws Error on a malformed blob.
  std::vector<std::uint8_t> save_history() const override;
  void restore_history(const std::vector<std::uint8_t>& blob) override;
  /// The broad phase leaves out pairs of two prescribed bodies: a particle set free needs a rebuild.
  void motion_changed(const ParticleState&) override { broad_.invalidate(); }

  const ContactParams& params() const { return params_; }
  BroadPhase& broad_phase() { return broad_; }
  const BroadPhase& broad_phase() const { return broad_; }
  const ContactHistory& history() const { return history_; }
  /// Contacts that exerted a force at the last step.
  std::size_t carrying_contacts() const { return carrying_; }
  /// Candidate pairs whose overlap was computed at the last step (not rejected by the AABB test).
  std::size_t narrow_phase_tests() const { return narrow_tests_; }
  /// Candidate pairs skipped at the last step because their apart certificate held (params().skip_apart).
  std::size_t skipped_apart() const { return skipped_; }

  /// Cumulative dissipation [J] since construction.
  double dissipated_viscous() const { return w_viscous_; }
  double dissipated_plastic() const { return w_plastic_; }
  double dissipated_friction() const { return w_friction_; }
  /// Energy stored in the contacts now [J].
  double stored() const;

 private:
  void rebuild_gather(std::size_t n_particles);
  void rebuild_schedules(const ParticleState& s, const ParticleOwners* owners);

  geometry::PosedShapes& shapes_;  ///< non-const: the narrow phase places lagging prescribed shapes
  ContactParams params_;
  std::unique_ptr<ForceLaw> law_;
  PairSettings settings_;
  BroadPhase broad_;
  ContactHistory history_;
  std::vector<PairForce> results_;
  std::vector<std::uint8_t> active_;        ///< per pair: results_ holds this step's result (else it exerts nothing)
  BodyTravel travel_;                        ///< the bodies' travel bounds for the apart certificates
  std::vector<std::int32_t> gather_start_;  ///< CSR over particles
  std::vector<std::int32_t> gather_item_;   ///< 2 * pair index + side (0: first, 1: second)
  std::size_t carrying_ = 0, narrow_tests_ = 0, skipped_ = 0;
  // The pairs per thread: contiguous ranges of the (key-sorted) records, balanced at each broad-phase rebuild by
  // whether the pair's boxes overlap (a narrow-phase test, weight 1) or not (0.1), and kept until the next, so a
  // record's lines stay with one thread from step to step (core/thread_blocks.hpp; a dynamic schedule moved them
  // between the cores every step). Scheduling only.
  ThreadBlocks pair_blocks_;
  // The gather's own split of the integrator's particle lists (core/particle_owners.hpp): the same lists and
  // order, the cuts weighted by each particle's pair count (1 + its gather items) at each rebuild, since the thread
  // that owns the rubble owns most of the pairs (an even split of the particles left one thread idle for 90 % of
  // the gather on the lab S1 scene in its second phase). Scheduling only.
  ParticleOwners gather_owners_;
  ThreadBlocks gather_free_runs_, gather_other_runs_;  ///< scratch of rebuild_schedules (capacity kept)
  std::uint64_t gather_owners_seen_ = ~std::uint64_t{0};  ///< generation of the integrator's owners they follow
  // The prescribed bodies in some candidate pair (ascending ids; rebuilt with the pairs and when motions change):
  // the ones whose lagging world shapes are placed each step (geometry/prescribed_poses.hpp).
  std::vector<std::int32_t> prescribed_in_pairs_;
  static constexpr std::size_t kCountStride = 8;  ///< 64 bytes between two threads' counters (tests, skipped)
  std::vector<std::size_t> thread_tests_;
  double w_viscous_ = 0.0, w_plastic_ = 0.0, w_friction_ = 0.0;
};

}  // namespace ridgedem::contact
