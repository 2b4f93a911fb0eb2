// ridgedem/scene/interactions.cpp — beams → coupling → contact for every scene kind (see interactions.hpp).
#include "scene/interactions.hpp"

#include <algorithm>
#include <limits>

#include "bonds/softening_law.hpp"
#include "core/error.hpp"

namespace ridgedem::scene {

void Lattice::add(BuiltFloe& floe, double thickness, double cell_size, const std::string& key) {
  first_beam.push_back(beams.size());
  material_key.push_back(key);
  if (floes++ == 0) {
    first_thickness = thickness;
    first_cell_size = cell_size;
  }
  for (const auto& f : floe.tessellation.faces) face_area_sum += f.area;
  face_count += floe.tessellation.faces.size();
  beams.insert(beams.end(), floe.beams.begin(), floe.beams.end());
  faces.insert(faces.end(), floe.beam_faces.begin(), floe.beam_faces.end());
}

namespace {

/// The softening law's check of each beam (G_f above the elastic energy at onset), naming the floe's G_f key.
void check_softening(const Lattice& lattice, const bonds::BeamSetOptions& o) {
  const auto law = bonds::softening_registry().create(o.softening, o.softening_params);
  for (std::size_t f = 0; f < lattice.floes; ++f) {
    const std::size_t end = f + 1 < lattice.floes ? lattice.first_beam[f + 1] : lattice.beams.size();
    for (std::size_t b = lattice.first_beam[f]; b < end; ++b) {
      bonds::Beam copy = lattice.beams[b];
      try {
        law->configure(copy);
      } catch (const InputError& e) {
        throw InputError(lattice.material_key[f] + ".G_f", format_number(copy.G_f), e.reason);
      }
    }
  }
}

}  // namespace

Interactions add_interactions(integrate::System& sys, Lattice&& lattice, const bonds::BeamSetOptions& beam_options,
                              std::optional<ContactSetup> contact, std::vector<AutoValue>& autos) {
  Interactions out;
  std::unique_ptr<bonds::BeamSet> beam_term;
  check_softening(lattice, beam_options);
  if (lattice.floes > 0)
    beam_term = std::make_unique<bonds::BeamSet>(std::move(lattice.beams), sys.state, beam_options);
  if (!contact) {
    if (beam_term) {
      out.beams = beam_term.get();
      sys.terms.push_back(std::move(beam_term));
    }
    return out;
  }
  contact::ContactParams cp = contact->params;
  if (!(cp.a_ref > 0.0) && lattice.floes > 0) {
    cp.a_ref = rule::a_ref(lattice.face_area_sum, lattice.face_count, lattice.first_thickness, lattice.first_cell_size);
    autos.push_back({"contact.a_ref", cp.a_ref, rule::kAref});
  }
  if (!(cp.skin > 0.0)) {
    double extent = std::numeric_limits<double>::infinity();
    for (std::size_t id = 0; id < sys.state.size(); ++id) {
      const geometry::Aabb box = sys.shapes->body[sys.state.shape[id]].aabb();
      extent = std::min(extent, (box.hi - box.lo).maxCoeff());
    }
    cp.skin = rule::skin(contact->skin_ratio, extent);
    autos.push_back({"contact.skin_ratio", cp.skin, rule::kSkinBodies, false});
  }
  auto contact_term = std::make_unique<contact::ContactModel>(*sys.shapes, cp);
  if (contact->period_y > 0.0) contact_term->broad_phase().set_periodic_y(contact->period_y, std::move(contact->y_invariant));
  out.contact = contact_term.get();
  if (beam_term) {
    auto coupling = std::make_unique<BondContactCoupling>(beam_term.get(), contact_term.get(), std::move(lattice.faces));
    out.beams = beam_term.get();
    out.coupling = coupling.get();
    sys.terms.push_back(std::move(beam_term));
    sys.terms.push_back(std::move(coupling));
  }
  sys.terms.push_back(std::move(contact_term));
  return out;
}

}  // namespace ridgedem::scene
