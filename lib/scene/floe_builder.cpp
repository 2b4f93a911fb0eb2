// ridgedem/scene/floe_builder.cpp — tessellated floe -> particles + beams.
#include "scene/floe_builder.hpp"

#include "core/error.hpp"
#include "geometry/mass_properties.hpp"

namespace ridgedem::scene {

BuiltFloe add_floe(const FloeSpec& spec, integrate::System& sys) {
  if (!(spec.density > 0.0))
    throw InputError("floe.density", std::to_string(spec.density), "must be positive");
  BuiltFloe out;
  out.tessellation = geometry::tessellate_floe(spec.tessellation);
  const auto& tess = out.tessellation;
  const Pose shift{spec.offset, spec.orientation.normalized()};  // world = offset + R · own
  out.particles.reserve(tess.cells.size());
  const std::size_t first = sys.state.size();
  for (const auto& cell : tess.cells) {
    const auto pf = geometry::principal_form(cell.shape.transformed(shift));
    const std::int32_t shape = sys.add_shape(pf.body);
    const double m = spec.density * pf.mass.volume;
    const Vec3 inertia = spec.density * pf.mass.inertia.diagonal();
    const std::int32_t id = sys.state.add(pf.pose.x, pf.pose.q, m, inertia, shape, spec.motion);
    sys.state.v[id] = spec.velocity;
    out.particles.push_back(id);
  }
  // Beams from the shared faces (ids offset to the particle ids of this floe).
  for (const auto& f : tess.faces) {
    bonds::BondFace bf;
    bf.i = static_cast<std::int32_t>(first + f.i);
    bf.j = static_cast<std::int32_t>(first + f.j);
    bf.b = f.width;
    bf.area = f.area;
    bf.centroid = shift.q * f.centroid + spec.offset;
    bf.normal = shift.q * f.normal;
    if (f.shift != 0) bf.offset_j = shift.q * Vec3(0.0, f.shift * spec.tessellation.width, 0.0);  // periodic_y image
    // The section's height direction is the floe's own z (world z for an unrotated floe).
    out.beams.push_back(bonds::make_beam(bf, sys.state, spec.material, shift.q * Vec3::UnitZ()));
    // Lateral face k of a ConvexPolyhedron::prism is face 2 + k (0 bottom, 1 top); principal_form keeps topology.
    BeamFaces bfa{bf.i, -1, bf.j, -1};
    const auto& ci = tess.cells[f.i];
    const auto& cj = tess.cells[f.j];
    for (std::size_t k = 0; k < ci.edge_neighbour.size(); ++k)
      if (ci.edge_neighbour[k] == f.j && ci.edge_shift[k] == f.shift) bfa.face_a = static_cast<std::int32_t>(2 + k);
    for (std::size_t k = 0; k < cj.edge_neighbour.size(); ++k)
      if (cj.edge_neighbour[k] == f.i && cj.edge_shift[k] == -f.shift) bfa.face_b = static_cast<std::int32_t>(2 + k);
    out.beam_faces.push_back(bfa);
    if (bfa.face_a >= 0) sys.set_face_exposed(bf.i, bfa.face_a, false);
    if (bfa.face_b >= 0) sys.set_face_exposed(bf.j, bfa.face_b, false);
  }
  return out;
}

}  // namespace ridgedem::scene
