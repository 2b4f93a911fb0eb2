// ridgedem/scene/scene_builder.hpp — CaseSpec -> integrate::System (bodies, shapes, environment).
//
// Each [[body]] becomes one particle. Its shape is built in the shape's own coordinates (box centred at the
// origin; prism = polygon extruded over z ∈ [−t/2, t/2]; OBJ = file coordinates, via geometry/obj_import.hpp),
// moved to its principal frame (exact polyhedral mass properties, geometry/mass_properties.hpp), and placed:
//   world point = position + R(axis, angle) · (p − a),  a = centroid (anchor = "centroid") or 0 ("origin"),
// so the particle has x = position + R (c − a), q = q(axis, angle) ⊗ q_principal, m = ρ V, J = ρ J_unit.
// Velocities: free bodies start with v^0 = velocity, omega^0 = angular_velocity (whole-step values, the
// Simulation shifts them to the half step); kinematic bodies keep them as their prescribed motion; fixed bodies
// must have zero velocities.
// Each [[floe]] becomes a tessellated, bonded floe (scene/floe_builder.hpp) after the bodies: its own frame is
// placed by world = position + R(axis, angle) · p_own, with p_own.z measured from the waterline of the floe at
// rest (case_spec.cpp). All floes share one BeamSet; contact covers every particle (bodies and cells) with the
// [contact] parameters, "auto" k_V = E/d̄ of floe[0] and "auto" A_ref = the mean shared-face area of all floes.
#pragma once
#include <string>
#include <vector>

#include "integrate/simulation.hpp"
#include "integrate/system.hpp"
#include "scene/case_spec.hpp"
#include "scene/ridging_setup.hpp"

namespace ridgedem::scene {

/// Per-body facts of the built scene (for `ridgedem info` and the result metadata).
struct BodyInfo {
  std::string name;
  double volume = 0.0;        ///< [m^3]
  double mass = 0.0;          ///< [kg]
  double height = 0.0;        ///< vertical extent of the posed shape [m]
  double draft_estimate = 0.0;  ///< ρ_i/ρ_w · height [m] (floating draft of an upright prismatic body)
  double bottom = 0.0, top = 0.0;  ///< z range of the posed shape [m]
};

/// Per-floe facts of a [[floe]] case.
struct FloeInfo {
  std::string name;
  std::vector<std::int32_t> particles;      ///< particle ids of its cells
  std::size_t first_beam = 0, n_beams = 0;  ///< its beams in the shared BeamSet
  geometry::FloeTessellationStats tessellation;
};

/// Handles into the interaction terms of `system` (null when the case has none). A [ridging] case sets them to
/// its own terms; a [[floe]] case adds beams → coupling → contact (in that order, like ridging) after the
/// bodies' terms; a [[body]]-only case with [contact] adds only the contact term.
struct Interactions {
  bonds::BeamSet* beams = nullptr;
  BondContactCoupling* coupling = nullptr;
  contact::ContactModel* contact = nullptr;
};

struct BuiltScene {
  integrate::System system;
  std::vector<BodyInfo> bodies;
  std::vector<FloeInfo> floes;
  Interactions interactions;
  /// Set for a [ridging] case: handles into `system` (its force terms stay where they are when the System is
  /// moved into a Simulation; call ridging->coupling->set_exposed_faces(&sim.system().exposed_faces) then).
  std::optional<RidgingScene> ridging;
};

/// Builds the system. Throws InputError (naming the body key) or GeometryError for bad shapes.
BuiltScene build_scene(const CaseSpec& spec);

/// Integrator parameters of the case ([run]).
integrate::SimulationParams simulation_params(const CaseSpec& spec);

}  // namespace ridgedem::scene
