// ridgedem/run/scene_observers.hpp — the observers and series columns each kind of scene registers with the run
// loop: contact (n_contacts), bonds (n_broken, n_softening, /beams, /failures) and the ridging experiment
// (δ, F, pusher force, D, W, ridge profiles; paper §2.2, §3.1; lib/MODEL.md §7.2–7.3).
#pragma once
#include <memory>
#include <vector>

#include "run/observer.hpp"
#include "run/series_table.hpp"
#include "scene/case_spec.hpp"
#include "scene/scene_builder.hpp"

namespace ridgedem::run {

struct SceneObservers {
  std::vector<Column> columns;                       ///< after the base columns, in this order
  std::vector<std::unique_ptr<Observer>> observers;  ///< called before the sampler, in this order
};

/// The set for a built scene: ridging, or the generic contact/bond set of a [[floe]]/[[body]] scene.
/// `particles`: the particle count (the built System may already have moved into the Simulation).
SceneObservers scene_observers(const scene::BuiltScene& built, const scene::CaseSpec& spec, std::size_t particles);

}  // namespace ridgedem::run
