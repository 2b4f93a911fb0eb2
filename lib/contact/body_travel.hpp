// ridgedem/contact/body_travel.hpp — per body, a running upper bound on how far any of its points has travelled.
//
// T_k grows at every update() by the largest displacement of a point of body k since the previous update:
// |x_k − x_k'| + 2 r_k |vec(q_k q_k'^{-1})| (translation plus the chord of the rotation angle θ, 2 r sin(θ/2),
// at the body's largest vertex radius r_k; the bound the broad phase uses, broad_phase.hpp), computed from the
// posed states themselves, so prescribed motion, restarts of the motion and jumps are covered as well as
// integrated steps. By the triangle inequality, every point of body k has moved by at most T_k(t) − T_k(t0)
// between any two updates t0 < t. Rounding: each increment is enlarged by a relative 1e-9 and by 16 ulps of
// (r_k + T_k), which exceeds the round-off of the increment (the quaternion product is accurate to a few ulps
// absolute) and of the running sum, so the bound holds in floating point too. Used by the apart certificates
// (apart_certificate.hpp). Allocation-free after the first update at a body count.
#pragma once
#include <cstdint>
#include <vector>

#include "core/particle_owners.hpp"
#include "core/particle_state.hpp"
#include "geometry/posed_shapes.hpp"

namespace ridgedem::contact {

class BodyTravel {
 public:
  /// Adds each body's displacement bound since the last call (in parallel by `owners`, deterministic). Returns
  /// true if the travels were restarted from zero instead (first call, a different body count, a body whose
  /// shape index changed, or after reset()): bounds taken before are then void.
  bool update(const ParticleState& s, const geometry::PosedShapes& shapes, const ParticleOwners* owners);
  /// Forgets the reference poses: the next update() restarts.
  void reset() { x_.clear(); }
  /// T_k [m], as of the last update().
  const std::vector<double>& travel() const { return t_; }

 private:
  std::vector<Vec3> x_;
  std::vector<Quat> q_;
  std::vector<double> r_, t_;
  std::vector<std::int32_t> shape_;
};

}  // namespace ridgedem::contact
