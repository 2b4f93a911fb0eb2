// ridgedem/contact/contact_history.hpp — per-pair contact state persisted across steps.
//
// One record per candidate pair (i < j), kept in a vector sorted by the pair key (i << 32 | j). At every
// broad-phase rebuild the sorted candidate list is merged with the old records: surviving pairs keep their
// history, new pairs start empty, dropped pairs (AABBs apart by more than the skin, hence not touching) are
// removed. The order is deterministic (sorted keys), independent of thread count.
// History per contact (MODEL.md §4.3): plastic overlap V_p, tangential spring force f_t, A_ref fixed when the
// contact opens, the narrow-phase OverlapHint, and the contact's energy accounting.
// Checkpoints: append_to()/read_from() write and read every history field of every record (one field list serves
// both directions), so ContactModel::restore_history() continues bit for bit; the apart certificate is a cache
// of the model's travel bounds and starts empty after a restore.
#pragma once
#include <cstdint>
#include <vector>

#include "core/types.hpp"
#include "geometry/overlap.hpp"

namespace ridgedem::contact {

inline std::uint64_t pair_key(std::int32_t i, std::int32_t j) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
}
inline std::int32_t key_first(std::uint64_t k) { return static_cast<std::int32_t>(k >> 32); }
inline std::int32_t key_second(std::uint64_t k) { return static_cast<std::int32_t>(k & 0xffffffffu); }

struct ContactRecord {
  std::uint64_t key = 0;            ///< pair_key(i, j), i < j
  geometry::OverlapHint hint{};     ///< narrow-phase temporal-coherence hint
  bool touching = false;            ///< V > 0 at the last evaluation
  std::int32_t apart_shift = 0;     ///< periodic image shift the apart certificate was made for (cache, below)
  double v_p = 0.0;                 ///< plastic (irrecoverable) overlap volume V_p [m^3]; reset on separation
  double a_ref = 0.0;               ///< reference area A_ref [m^2], fixed when the contact opens
  Vec3 f_t = Vec3::Zero();          ///< tangential spring force on i [N]
  // Last evaluation (diagnostics, stability hint):
  double volume = 0.0;              ///< V [m^3]
  double area = 0.0;                ///< A_c = |S| [m^2]
  double f_rest = 0.0;              ///< non-elastic normal force f_n - f_e [N] (trapezoidal dissipation booking)
  double f_n = 0.0;                 ///< normal force magnitude [N] (>= 0)
  double k_n = 0.0;                 ///< normal stiffness dF_n/ddelta [N/m]
  double m_eff = 0.0;               ///< effective mass m* [kg]
  double stored = 0.0;              ///< stored energy: W(V - V_p) + |f_t|^2 / (2 k_t) [J]
  // Energy dissipated by this contact during its current life [J]:
  double w_viscous = 0.0, w_plastic = 0.0, w_friction = 0.0;
  // Not history but a cache (not in checkpoints; a restored record starts without it): the pair is apart and
  // cannot touch while T_i + T_j < apart_until (apart_certificate.hpp); 0 = no certificate.
  double apart_until = 0.0;
};

class ContactHistory {
 public:
  /// Merges the sorted, unique candidate keys into the records (see file comment). Allocation amortised.
  void merge(const std::vector<std::uint64_t>& sorted_keys);
  std::vector<ContactRecord>& records() { return records_; }
  const std::vector<ContactRecord>& records() const { return records_; }
  std::size_t size() const { return records_.size(); }
  /// Pointer to the record of (i, j) with i < j, or nullptr.
  const ContactRecord* find(std::int32_t i, std::int32_t j) const;

  /// Checkpoint image: appends every record, field by field (host byte order; same build restarts), to `blob`.
  void append_to(std::vector<std::uint8_t>& blob) const;
  /// Replaces the records by those stored by append_to() at blob[pos...]; returns the position after them.
  /// Throws Error on a truncated image or keys that are not sorted and unique.
  std::size_t read_from(const std::vector<std::uint8_t>& blob, std::size_t pos);

 private:
  std::vector<ContactRecord> records_, scratch_;
};

}  // namespace ridgedem::contact
