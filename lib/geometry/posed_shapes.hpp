// ridgedem/geometry/posed_shapes.hpp — the world-posed copy of every particle's shape, refreshed once per
// step by the integrator (in parallel) and read by contact and hydro. Allocation-free after set-up. The world
// shape of a fixed or kinematic body may lag its pose during a run (its box never does): readers that need it call
// make_current (geometry/prescribed_poses.hpp).
#pragma once
#include <vector>

#include "core/particle_state.hpp"
#include "geometry/convex_polyhedron.hpp"
#include "geometry/prescribed_poses.hpp"

namespace ridgedem::geometry {

struct PosedShapes {
  std::vector<ConvexPolyhedron> body;   ///< shape table in body (principal) frames, indexed by state.shape
  std::vector<ConvexPolyhedron> world;  ///< one per particle, posed at the current x, q
  std::vector<Aabb> aabb;               ///< one per particle
  PrescribedPoses prescribed;           ///< kept rotations of the fixed and kinematic bodies

  /// The per-step posing of particle i (integrate::Simulation::pose_shapes): in full for a free body, the box only
  /// for a prescribed one. Call prescribed.reset(s, body) first whenever the state's size or motions were set anew.
  void pose(const ParticleState& s, std::size_t i) { prescribed.pose(s, i, body, world, aabb); }
  /// world[i] at the state's pose (see the file comment).
  void make_current(const ParticleState& s, std::size_t i) { prescribed.make_current(s, i, body, world); }

  /// Resizes to the state and poses every particle (parallel, deterministic).
  void update(const ParticleState& s) {
    const std::size_t n = s.size();
    if (world.size() != n) { world.resize(n); aabb.resize(n); }
    prescribed.reset(s, body);  // every world shape is current below
#pragma omp parallel for schedule(static) if (n >= 512)
    for (std::size_t i = 0; i < n; ++i) {
      body[s.shape[i]].transform_into(s.pose(i), world[i], &aabb[i]);
    }
  }
};

}  // namespace ridgedem::geometry
