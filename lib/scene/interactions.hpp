// ridgedem/scene/interactions.hpp — the one assembly path of every scene kind: beams → coupling → contact
// (hydro is added by the Simulation). The lattice rules (A_ref, the skin of a body-only case) are applied here.
// Model: lib/MODEL.md §2 (beams), §4 (contact).
#pragma once
#include <optional>
#include <vector>

#include "bonds/beam_set.hpp"
#include "contact/contact_model.hpp"
#include "integrate/system.hpp"
#include "scene/bond_contact_coupling.hpp"
#include "scene/floe_builder.hpp"
#include "scene/resolve.hpp"

namespace ridgedem::scene {

/// The beams of every tessellated floe of a scene (in the order the floes were added) and what the lattice
/// rules need.
struct Lattice {
  std::vector<bonds::Beam> beams;
  std::vector<BeamFaces> faces;  ///< parallel to beams
  double face_area_sum = 0.0;    ///< over every shared face of every floe [m^2]
  std::size_t face_count = 0;
  std::size_t floes = 0;
  double first_thickness = 0.0, first_cell_size = 0.0;  ///< floe[0]'s h and d [m]
  std::vector<std::size_t> first_beam;      ///< per floe: its first beam in `beams`
  std::vector<std::string> material_key;    ///< per floe: the case section of its material ("ice", "floe[1]")

  /// Takes the beams of `floe` (its particles are already in the System); `material_key` names its material in
  /// messages.
  void add(BuiltFloe& floe, double thickness, double cell_size, const std::string& material_key);
};

/// Handles into the interaction terms of a System (null when the scene has none).
struct Interactions {
  bonds::BeamSet* beams = nullptr;
  BondContactCoupling* coupling = nullptr;
  contact::ContactModel* contact = nullptr;
};

/// Contact settings of a scene. `params` has the value rules applied; a_ref <= 0 = "auto" (rule::a_ref over the
/// lattice); skin <= 0 = skin_ratio × the smallest body's largest AABB extent (a case without floes).
struct ContactSetup {
  contact::ContactParams params;
  double skin_ratio = 0.0;
  double period_y = 0.0;                   ///< > 0: periodic along y (minimum-image contacts) [m]
  std::vector<std::uint8_t> y_invariant;   ///< per particle, exempt from images (with period_y)
};

/// Appends beams (if the lattice has any), the bond→contact coupling and contact (if `contact` is set) to
/// sys.terms, in that order. Lattice rules applied are appended to `autos`.
Interactions add_interactions(integrate::System& sys, Lattice&& lattice, const bonds::BeamSetOptions& beam_options,
                              std::optional<ContactSetup> contact, std::vector<AutoValue>& autos);

}  // namespace ridgedem::scene
