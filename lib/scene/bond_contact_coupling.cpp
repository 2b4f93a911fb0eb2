// ridgedem/scene/bond_contact_coupling.cpp
#include "scene/bond_contact_coupling.hpp"

#include <cstring>

#include "core/error.hpp"

namespace ridgedem::scene {

BondContactCoupling::BondContactCoupling(const bonds::BeamSet* beams, contact::ContactModel* contact,
                                         std::vector<BeamFaces> beam_faces)
    : beams_(beams), contact_(contact), faces_(std::move(beam_faces)) {
  if (beams_ && faces_.size() != beams_->size())
    throw Error("BondContactCoupling: " + std::to_string(faces_.size()) + " beam-face records for " +
                std::to_string(beams_->size()) + " beams");
  if (beams_ && contact_) {
    const bonds::BeamSet* b = beams_;
    contact_->broad_phase().set_exclusion([b](std::int32_t i, std::int32_t j) { return b->excludes_contact(i, j); });
  }
}

void BondContactCoupling::accumulate(const ForceContext&, ParticleState&) {
  if (!beams_) return;
  const auto& ev = beams_->events();
  bool invalidate = false;
  for (; cursor_ < ev.size(); ++cursor_) {
    const auto& e = ev[cursor_];
    if (e.kind == bonds::BondEventKind::softening_onset) invalidate = true;
    if (e.kind == bonds::BondEventKind::broken && exposed_ && !exposed_->empty()) {
      const BeamFaces& f = faces_[e.beam];
      if (f.face_a >= 0) (*exposed_)[f.particle_a] |= (1u << f.face_a);
      if (f.face_b >= 0) (*exposed_)[f.particle_b] |= (1u << f.face_b);
    }
  }
  if (invalidate && contact_) contact_->broad_phase().invalidate();
}

std::vector<std::uint8_t> BondContactCoupling::save_history() const {
  std::vector<std::uint8_t> blob(sizeof(std::uint64_t));
  const std::uint64_t c = cursor_;
  std::memcpy(blob.data(), &c, sizeof c);
  if (exposed_) {
    const std::size_t n = exposed_->size() * sizeof(std::uint32_t);
    blob.resize(blob.size() + n);
    if (n) std::memcpy(blob.data() + sizeof c, exposed_->data(), n);
  }
  return blob;
}

void BondContactCoupling::restore_history(const std::vector<std::uint8_t>& blob) {
  if (blob.size() < sizeof(std::uint64_t)) throw Error("bond_contact_coupling: checkpoint history is truncated");
  std::uint64_t c = 0;
  std::memcpy(&c, blob.data(), sizeof c);
  cursor_ = c;
  const std::size_t n = blob.size() - sizeof c;
  if (exposed_ && n) {
    if (n != exposed_->size() * sizeof(std::uint32_t))
      throw Error("bond_contact_coupling: checkpoint drag mask has the wrong size");
    std::memcpy(exposed_->data(), blob.data() + sizeof c, n);
  }
}

}  // namespace ridgedem::scene
