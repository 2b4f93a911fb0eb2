// ridgedem/contact/broad_phase.hpp — candidate contact pairs: a cell list over AABBs inflated by a Verlet skin
// (Allen & Tildesley 1987 §5.3), large bodies tested against all, optional minimum-image periodicity along y.
// Output sorted and independent of the thread count. Model: MODEL.md §4.4.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "core/particle_state.hpp"
#include "core/particle_owners.hpp"
#include "geometry/posed_shapes.hpp"

namespace ridgedem::contact {

/// Binning: small bodies in a dense uniform grid whose cell edge is the largest small inflated extent (a body
/// covers at most 2 cells per axis; the edge grows if the grid would exceed ~4 cells per body); bodies larger
/// than large_body_factor × the median extent are not binned. A pair is reported by the cell holding the lower
/// corner of the two boxes' intersection; pairs with no free body, excluded pairs (intact beams) and listed
/// exclusions are skipped. Keys are i << 32 | j, i < j, sorted.
/// Rebuild rule: a vertex of body k has moved at most |x_k − x_k^0| + 2 r_k |vec(q_k q_k^{0,−1})| since the
/// build, so while that stays ≤ skin/2 the list is a superset of the touching pairs; update() rebuilds beyond
/// that, when the body count changes, or after invalidate().
/// Periodic along y (set_periodic_y): bodies stand for all copies x + m W e_y (never wrapped); a candidate is
/// (i, j, shift). Each non-invariant body's inflated y-extent must be below W/2 (GeometryError otherwise), so at
/// most one image of j meets i. y is binned modulo W with integer cell ranges (padded by 1e-9 W), so rounding at
/// the seam neither loses nor duplicates a pair. y-invariant bodies (the rigid floe) are met with shift 0 only.
/// A pair that stays a candidate across a rebuild keeps its shift (bodies move ≤ skin/2 between rebuilds).
class BroadPhase {
 public:
  /// True if the pair (i < j) must not be a contact candidate. Called only at rebuilds, from one thread.
  using Exclusion = std::function<bool(std::int32_t, std::int32_t)>;

  /// skin [m] >= 0; large_body_factor [-] > 1.
  explicit BroadPhase(double skin = 0.0, double large_body_factor = 4.0);

  void set_exclusion(Exclusion predicate);
  /// Sorted, unique pair keys (pair_key(i, j), i < j) that are never candidates.
  void set_excluded_pairs(std::vector<std::uint64_t> sorted_keys);
  /// Forces a rebuild at the next update().
  void invalidate() { dirty_ = true; }

  /// Periodic along y with period `period` [m] (> 0; 0 switches it off). `y_invariant[k] != 0` marks body k as
  /// exempt from images (it spans the periodic direction; met only at shift 0); missing entries count as 0.
  /// Throws InputError for a negative or non-finite period.
  void set_periodic_y(double period, std::vector<std::uint8_t> y_invariant = {});
  bool periodic() const { return period_ > 0.0; }
  double period_y() const { return period_; }
  /// Periodic only: image shift s of the second body of pairs()[k] (the pair is i with j + s W e_y); empty
  /// otherwise.
  const std::vector<std::int32_t>& shifts() const { return shifts_; }
  /// Shift of the candidate `key`, looked up at index k first (records merged from pairs() are in the same
  /// order), else by binary search; 0 if not periodic or not a candidate.
  std::int32_t shift_of(std::size_t k, std::uint64_t key) const;
  /// World translation of the second body's image for pairs()[k] (see shift_of) [m].
  Vec3 image_offset(std::size_t k, std::uint64_t key) const {
    return Vec3(0.0, shift_of(k, key) * period_, 0.0);
  }

  /// Rebuilds the list if the rule above demands it; returns true if it did. `shapes` must be posed at `s`. `owners`
  /// (the integrator's particle owners, ForceContext::owners) only schedule the displacement check.
  bool update(const ParticleState& s, const geometry::PosedShapes& shapes, const ParticleOwners* owners = nullptr);

  const std::vector<std::uint64_t>& pairs() const { return pairs_; }
  std::int64_t rebuilds() const { return rebuilds_; }
  double skin() const { return skin_; }
  std::size_t num_large() const { return large_.size(); }
  /// Largest vertex displacement bound since the last build [m] (as of the last update()).
  double max_displacement() const { return max_disp_; }

 private:
  void rebuild(const ParticleState& s, const geometry::PosedShapes& shapes);
  void rebuild_periodic(const ParticleState& s);
  bool keep(const ParticleState& s, std::int32_t i, std::int32_t j) const;

  double skin_, large_factor_;
  bool dirty_ = true;
  std::int64_t rebuilds_ = 0;
  double max_disp_ = 0.0;
  Exclusion exclude_;
  std::vector<std::uint64_t> excluded_;
  std::vector<std::uint64_t> pairs_;
  // Periodic along y:
  double period_ = 0.0;
  std::vector<std::uint8_t> y_invariant_;
  std::vector<std::int32_t> shifts_;
  std::vector<std::int64_t> wrap_, ylo_cell_, yhi_cell_;  // per body: floor(lo_y / W), y cell range (unwrapped)
  std::vector<double> ywlo_, ywhi_;                       // per body: inflated y range translated by -wrap W
  std::vector<std::vector<std::pair<std::uint64_t, std::int32_t>>> thread_shifted_;
  // Build snapshot:
  std::vector<Vec3> x0_;
  std::vector<Quat> q0_;
  std::vector<double> radius_;
  // Scratch (capacity reused across rebuilds):
  std::vector<geometry::Aabb> box_;
  std::vector<std::int32_t> small_, large_, cell_start_, cell_items_, first_start_;
  std::vector<double> extent_, median_scratch_;
  std::vector<std::vector<std::uint64_t>> thread_pairs_;
};

}  // namespace ridgedem::contact
