// ridgedem/scene/floe_builder.hpp — a deformable ice floe as particles and beams (lib/MODEL.md §1.2, §2.1): CVT
// prisms become particles, every shared lateral face a beam of section b × h, masked out of the drag until it breaks.
// A y-periodic tessellation gives beams to the neighbour's image at y ± W. Knows no scenario.
#pragma once
#include <cstdint>
#include <vector>

#include "bonds/beam.hpp"
#include "core/particle_state.hpp"
#include "geometry/floe_tessellation.hpp"
#include "integrate/system.hpp"

namespace ridgedem::scene {

struct FloeSpec {
  geometry::FloeTessellationParams tessellation;  ///< in the floe's own frame (x ∈ [0, L_f], y ∈ [0, W])
  Vec3 offset = Vec3::Zero();    ///< translation of the floe's frame into the world [m]
  Quat orientation = Quat::Identity();  ///< rotation of the floe's frame about its origin, applied before `offset`
  double density = 0.0;          ///< rho_i [kg m^-3]
  bonds::BeamMaterial material;  ///< E, nu, sigma_f, tau_f, G_f
  Motion motion = Motion::free;  ///< all cells (a driver may change a strip to kinematic afterwards)
  Vec3 velocity = Vec3::Zero();  ///< initial (free) or prescribed (kinematic) velocity [m s^-1]
};

/// For a beam: which lateral face of each of its two particles it joins (for the drag mask).
struct BeamFaces {
  std::int32_t particle_a = -1, face_a = -1, particle_b = -1, face_b = -1;
};

struct BuiltFloe {
  std::vector<std::int32_t> particles;  ///< particle ids, in cell order
  std::vector<bonds::Beam> beams;       ///< one per shared face (FloeTessellation::faces order)
  std::vector<BeamFaces> beam_faces;    ///< parallel to `beams`
  geometry::FloeTessellation tessellation;
};

/// Adds the floe's particles to `sys` (state, shapes, drag mask) and returns its beams (not yet in a BeamSet, so
/// several floes can share one). Throws InputError / GeometryError from the tessellation.
BuiltFloe add_floe(const FloeSpec& spec, integrate::System& sys);

}  // namespace ridgedem::scene
