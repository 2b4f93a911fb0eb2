// ridgedem/scene/scene_builder.hpp — build_scene(): a resolved CaseSpec assembled into an integrate::System, by one
// path for every scene kind: particles ([[body]] bodies then [[floe]] floes, or the ridging scene) → beams →
// coupling → contact (scene/interactions.hpp) → the time step (stable-step estimate, no Simulation needed).
// Body placement and floe frames: lib/MODEL.md §1.2 and §7.1.
#pragma once
#include <string>
#include <vector>

#include "integrate/simulation.hpp"
#include "integrate/system.hpp"
#include "scene/case_spec.hpp"
#include "scene/interactions.hpp"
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

struct BuiltScene {
  integrate::System system;
  std::vector<BodyInfo> bodies;
  std::vector<FloeInfo> floes;
  Interactions interactions;
  /// Set for a [ridging] case: handles into `system` (its force terms stay where they are when the System is
  /// moved into a Simulation; call ridging->coupling->set_exposed_faces(&sim.system().exposed_faces) then).
  std::optional<RidgingScene> ridging;
  integrate::StableStep stable_step;  ///< the estimate at the initial state (what the Simulation will compute)
  double dt = 0.0;                    ///< the step used [s]: run.dt, or dt_safety × the estimate for "auto"
  Provenance provenance;              ///< every default and every rule applied (value rules, A_ref, skin, dt)
};

/// Builds the system and resolves the lattice rules and dt. Throws InputError (naming the case key: a body key, or
/// run.dt above the estimate) or GeometryError for bad shapes.
BuiltScene build_scene(const CaseSpec& spec);

/// Integrator parameters of the case ([run]) with the step resolved by build_scene (preferred).
integrate::SimulationParams simulation_params(const CaseSpec& spec, const BuiltScene& built);
/// Integrator parameters of the case ([run]); "auto" is left to the Simulation (same rule, same bits).
integrate::SimulationParams simulation_params(const CaseSpec& spec);

}  // namespace ridgedem::scene
