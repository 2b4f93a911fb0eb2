// ridgedem/geometry/prescribed_poses.hpp — posing the prescribed bodies (fixed and kinematic) without redoing what
// their motion cannot change, and their world shapes only where a reader needs them.
//
// A fixed body never moves; a kinematic body of the ridging scenes (the pusher, the kinematic far field:
// lib/MODEL.md §7.5) only translates. Per prescribed body this keeps the rotated vertices and normals R(q) v, R(q) n
// (ConvexPolyhedron::rotate_into) and their extents, rebuilt whenever q changes (compared bit for bit). Each step
// its box is x + the extents — the same bits as the box of the posed vertices, since rounding x + r is monotone in
// r — and its world shape is placed (x + R v: ConvexPolyhedron::place_rotated_into, the same bits as
// transform_into) only by make_current(), which the contact model calls for the prescribed end of a pair whose
// boxes overlap. Nothing else reads a prescribed body's world shape during a run (buoyancy and drag act on free
// bodies; buoyancy's load of a body being released uses its box and body shape; output poses its own copies).
// Free bodies are always posed in full.
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/particle_state.hpp"
#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::geometry {

class PrescribedPoses {
 public:
  /// Sizes the store for the state's prescribed bodies (free ones get none) and forgets everything kept.
  void reset(const ParticleState& s, const std::vector<ConvexPolyhedron>& body) {
    const std::size_t n = s.size();
    offset_.assign(n, -1);
    rotated_.assign(n, 0);
    placed_.assign(n, 0);
    x_.assign(n, Vec3::Zero());
    q_.assign(n, Quat::Identity());
    extent_.assign(n, Aabb{});
    std::size_t total = 0;
    if (enabled_)
      for (std::size_t i = 0; i < n; ++i) {
        if (s.is_free(i)) continue;
        offset_[i] = static_cast<std::int64_t>(total);
        total += static_cast<std::size_t>(body[s.shape[i]].num_rotated());
      }
    rot_.assign(total, Vec3::Zero());
  }
  bool fits(const ParticleState& s) const { return offset_.size() == s.size(); }
  /// Off: every body posed in full every step (the reference the contact rung compares against; takes effect at
  /// the next reset). On by default.
  void set_enabled(bool on) { enabled_ = on; }
  bool enabled() const { return enabled_; }

  /// Poses particle i: a free body (or one that was free at reset) in full into world[i] and box; a prescribed body's
  /// box only (its world shape is placed by make_current). Thread-safe across distinct i.
  void pose(const ParticleState& s, std::size_t i, const std::vector<ConvexPolyhedron>& body,
            std::vector<ConvexPolyhedron>& world, std::vector<Aabb>& box) {
    const ConvexPolyhedron& b = body[s.shape[i]];
    const std::int64_t off = offset_[i];
    if (s.is_free(i) || off < 0) {
      b.transform_into(s.pose(i), world[i], &box[i]);
      if (off >= 0) rotated_[i] = placed_[i] = 0;  // a released body that becomes prescribed again starts afresh
      return;
    }
    if (!rotated_[i] || !same_bits(q_[i].coeffs(), s.q[i].coeffs())) {
      Vec3* rot = rot_.data() + off;
      b.rotate_into(s.q[i], rot);
      Aabb e;
      for (int k = 0; k < b.num_vertices(); ++k) e.expand(rot[k]);
      extent_[i] = e;
      q_[i] = s.q[i];
      rotated_[i] = 1;
      placed_[i] = 0;
    }
    box[i].lo = s.x[i] + extent_[i].lo;
    box[i].hi = s.x[i] + extent_[i].hi;
  }

  /// world[i] posed at the state's x[i], q[i] (placed from the kept rotation if it lags; nothing for a free body,
  /// which pose() posed in full). Not thread-safe for the same i.
  void make_current(const ParticleState& s, std::size_t i, const std::vector<ConvexPolyhedron>& body,
                    std::vector<ConvexPolyhedron>& world) {
    if (i >= offset_.size() || offset_[i] < 0 || s.is_free(i) || !rotated_[i]) return;
    if (placed_[i] && same_bits(x_[i], s.x[i])) return;
    body[s.shape[i]].place_rotated_into(s.x[i], rot_.data() + offset_[i], world[i]);
    x_[i] = s.x[i];
    placed_[i] = 1;
  }
  /// False while a prescribed body's world shape lags its pose.
  bool current(const ParticleState& s, std::size_t i) const {
    return i >= offset_.size() || offset_[i] < 0 || s.is_free(i) || (placed_[i] && same_bits(x_[i], s.x[i]));
  }

 private:
  template <class A, class B>
  static bool same_bits(const A& a, const B& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
  }
  bool enabled_ = true;
  std::vector<std::int64_t> offset_;  ///< first entry of a prescribed body's rotation in rot_ (-1: none)
  std::vector<std::uint8_t> rotated_; ///< rot_ and extent_ hold R(q_[i])
  std::vector<std::uint8_t> placed_;  ///< world[i] was placed from them at x_[i]
  std::vector<Vec3> x_;
  std::vector<Quat> q_;
  std::vector<Aabb> extent_;          ///< box of the rotated vertices
  std::vector<Vec3> rot_;
};

}  // namespace ridgedem::geometry
