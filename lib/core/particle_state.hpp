// ridgedem/core/particle_state.hpp — the particle state as flat arrays (structure of arrays).
// Lives in core so that force modules (bonds, contact, hydro) read and write it without importing the
// integrator. Every array has one entry per particle; index i is the particle id.
//
// Conventions: the body frame of a particle is its principal frame with the origin at its centroid, so the
// inertia tensor is diagonal there; q maps body to world. Velocities are the central-difference half-step
// values v^{n-1/2}, omega^{n-1/2} between steps (MODEL.md §6).
#pragma once
#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace ridgedem {

/// How a body moves: integrated, never moving, or moving with a prescribed velocity.
enum class Motion : std::uint8_t { free = 0, fixed = 1, kinematic = 2 };

struct ParticleState {
  std::vector<Vec3> x;          ///< centroid [m]
  std::vector<Quat> q;          ///< orientation, body (principal) frame -> world
  std::vector<Vec3> v;          ///< centroid velocity [m/s]
  std::vector<Vec3> omega;      ///< angular velocity, world frame [rad/s]
  std::vector<double> mass;     ///< [kg]; infinite bodies (fixed/kinematic) keep their real mass here
  std::vector<Vec3> inertia;    ///< principal moments of inertia [kg m^2], body frame
  std::vector<std::int32_t> shape;  ///< index into the scene's shape table
  std::vector<Motion> motion;
  std::vector<Vec3> force;      ///< force accumulator for the current step [N]
  std::vector<Vec3> torque;     ///< torque accumulator about the centroid, world frame [N m]

  std::size_t size() const { return x.size(); }

  /// Appends a particle at rest; returns its id.
  std::int32_t add(const Vec3& x0, const Quat& q0, double m, const Vec3& principal_inertia,
                   std::int32_t shape_id, Motion kind) {
    x.push_back(x0);
    q.push_back(q0);
    v.push_back(Vec3::Zero());
    omega.push_back(Vec3::Zero());
    mass.push_back(m);
    inertia.push_back(principal_inertia);
    shape.push_back(shape_id);
    motion.push_back(kind);
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    return static_cast<std::int32_t>(x.size() - 1);
  }

  Pose pose(std::size_t i) const { return Pose{x[i], q[i]}; }
  bool is_free(std::size_t i) const { return motion[i] == Motion::free; }
};

}  // namespace ridgedem
