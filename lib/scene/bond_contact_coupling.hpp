// ridgedem/scene/bond_contact_coupling.hpp — hands broken and softening bonds over to contact and drag.
//
// A ForceTerm placed between the beams and the contacts in System::terms (it adds no force). After the beams
// have been evaluated at t^n it reads the new bond events (bonds/beam_set.hpp):
//   * softening onset: the pair becomes a contact candidate (MODEL.md §1.2 item 7: a softening beam no longer
//     carries full compression, so contact must take over) — the broad phase is invalidated so that its next
//     update, in the contact term of this same step, includes the pair (the exclusion predicate asks the beams);
//   * broken: the two lateral faces the beam joined become exposed to the water (drag on rubble).
// Deterministic: events are appended in beam order within a step.
#pragma once
#include <cstdint>
#include <vector>

#include "bonds/beam_set.hpp"
#include "contact/contact_model.hpp"
#include "core/force_term.hpp"
#include "scene/floe_builder.hpp"

namespace ridgedem::scene {

class BondContactCoupling final : public ForceTerm {
 public:
  /// `beams` and `contact` must outlive this term. `beam_faces` is parallel to the BeamSet's beams.
  BondContactCoupling(const bonds::BeamSet* beams, contact::ContactModel* contact, std::vector<BeamFaces> beam_faces);

  /// The drag mask to update on breakage (System::exposed_faces of the System inside the Simulation; its address
  /// is stable once the Simulation owns the System). Null = no drag mask.
  void set_exposed_faces(std::vector<std::uint32_t>* mask) { exposed_ = mask; }

  std::string name() const override { return "bond_contact_coupling"; }
  void accumulate(const ForceContext& ctx, ParticleState& state) override;
  void add_to_ledger(EnergyLedger&) const override {}
  std::vector<std::uint8_t> save_history() const override;
  void restore_history(const std::vector<std::uint8_t>& blob) override;

 private:
  const bonds::BeamSet* beams_;
  contact::ContactModel* contact_;
  std::vector<BeamFaces> faces_;
  std::vector<std::uint32_t>* exposed_ = nullptr;
  std::size_t cursor_ = 0;  ///< events already handled
};

}  // namespace ridgedem::scene
