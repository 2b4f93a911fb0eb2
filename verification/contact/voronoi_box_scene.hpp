// verification/contact/voronoi_box_scene.hpp — the standard polyhedral-contact throughput scene of
// bench/data/README.md: the Voronoi cells of voronoi-box-<n>.obj inside six fixed walls (the box
// faces), gravity 9.81 m/s^2, density 2600 kg/m^3, volume_linear law k = 1e8 N/m^3, tangential spring with
// Coulomb friction tan(0.5 rad), dt = 1e-4 s. Shared by the `contact` rung and bench/bench_contact.cpp.
#pragma once
#include <string>

#include "contact_scene.hpp"
#include "geometry/obj_import.hpp"

namespace ridgedem::verify {

struct VoronoiBox {
  integrate::System sys;
  contact::ContactModel* contact = nullptr;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  ///< the box [m]
  std::size_t cells = 0;
};

inline contact::ContactParams voronoi_box_params() {
  contact::ContactParams p;
  p.law = "volume_linear";
  p.k_v = 1e8;
  p.friction = std::tan(0.5);
  p.tangential_ratio = 0.5;
  p.torque = "centroid";  // Yade-like reference law
  p.skin = 0.01;
  return p;
}

/// The scene from already imported cells (import once, build several runs). geometry::import_obj_file was not
/// reproducible bit for bit from call to call (CGAL's hull order varied; cell 198 of voronoi-box-512 came out
/// with permuted faces and normals differing by 1e-15..1e-12); it now orders the face planes canonically and
/// is (test_obj_import), but a determinism test still builds its runs from the same bodies.
inline VoronoiBox make_voronoi_box(const std::vector<geometry::ImportedBody>& bodies, const contact::ContactParams& p) {
  VoronoiBox vb;
  vb.sys.environment.gravity = Vec3(0, 0, -9.81);
  geometry::Aabb box;
  for (const auto& b : bodies) {
    add_body(vb.sys, b.shape, 2600.0, Motion::free);
    const auto a = b.shape.aabb();
    box.expand(a.lo);
    box.expand(a.hi);
  }
  vb.cells = bodies.size();
  // The cells were inflated by 0.3 %: the box is the tessellated domain, i.e. the rounded hull of the cells.
  vb.lo = (box.lo * 1000.0).array().round() / 1000.0;
  vb.hi = (box.hi * 1000.0).array().round() / 1000.0;
  const double t = 0.3;
  const Vec3 c = 0.5 * (vb.lo + vb.hi), e = 0.5 * (vb.hi - vb.lo) + Vec3::Constant(t);
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      Vec3 half = e, centre = c;
      half[axis] = 0.5 * t;
      centre[axis] = side == 0 ? vb.lo[axis] - 0.5 * t : vb.hi[axis] + 0.5 * t;
      add_body(vb.sys, posed_box(half, centre), 2600.0, Motion::fixed);
    }
  vb.contact = add_contact(vb.sys, p);
  return vb;
}

inline VoronoiBox make_voronoi_box(const std::string& obj_path, const contact::ContactParams& p) {
  return make_voronoi_box(geometry::import_obj_file(obj_path), p);
}

/// Total mass of the first n bodies (the cells) and the smallest cell volume (density 2600 kg/m^3 of the scene).
struct PileScales {
  double mass = 0.0, v_min = 1e9;
};
inline PileScales pile_scales(const ParticleState& s, std::size_t n) {
  PileScales p;
  for (std::size_t i = 0; i < n; ++i) {
    p.mass += s.mass[i];
    p.v_min = std::min(p.v_min, s.mass[i] / 2600.0);
  }
  return p;
}

}  // namespace ridgedem::verify
