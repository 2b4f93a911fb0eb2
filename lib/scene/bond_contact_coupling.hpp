// ridgedem/scene/bond_contact_coupling.hpp — hands softening and broken bonds over to contact and drag: a
// ForceTerm between the beams and the contacts (no force) that makes a softening pair a contact candidate and
// exposes a broken beam's faces to the water (lib/MODEL.md §1.2 item 7). Events in beam order: deterministic.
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
