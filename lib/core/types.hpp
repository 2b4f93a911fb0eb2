// ridgedem/core/types.hpp — the fixed-size linear-algebra types every module uses.
// All quantities are SI. Public headers expose these Eigen types directly.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace ridgedem {

using Real = double;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;  ///< unit quaternion; maps body frame -> world frame

/// Rigid pose: world point = x + R(q) * body point.
struct Pose {
  Vec3 x = Vec3::Zero();
  Quat q = Quat::Identity();
  Vec3 to_world(const Vec3& p_body) const { return x + q * p_body; }
  Vec3 to_body(const Vec3& p_world) const { return q.conjugate() * (p_world - x); }
};

/// Skew-symmetric cross-product matrix [a]x with [a]x b = a x b.
inline Mat3 skew(const Vec3& a) {
  Mat3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

}  // namespace ridgedem
