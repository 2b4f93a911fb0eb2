// ridgedem/hydro/submerged_part.hpp — volume and centroid of the part of a rigid convex body below a plane,
// evaluated in the body frame with per-shape precomputed face data (the fast path of hydro::Buoyancy).
//
// Method (divergence theorem, exact up to round-off; model.md §5): with an apex a ON the cutting plane
// n·r = d, the part below is the union of the pyramids with apex a over the below-parts P_f of the body's faces
// (the section polygon lies in the plane through a and contributes nothing). With h_f = d_f − n_f·a the height
// of face f's plane over a (signed), A_f and c_f the area and centroid of P_f,
//   V_s = Σ_f h_f A_f / 3,   ∫ r dV = Σ_f (h_f A_f / 3) (a + 3 c_f) / 4     (a pyramid's centroid is 3/4 of
// the way from its apex to its base centroid). Faces wholly below the plane use their area and centroid
// precomputed once per shape (ShapeFaceTable); faces wholly above are skipped; only the faces the plane crosses
// are clipped (Sutherland & Hodgman 1974, one half-plane) and fanned. The section (waterplane) area follows for
// free from the closed-surface identity Σ (outward area vectors of the part's boundary) = 0:
//   A_wp = −n · Σ_f A_f n_f.
// Working in the body frame (the principal frame with the origin at the centroid, so coordinates are of the
// particle's size wherever the particle is) keeps the round-off relative to the particle, not to its distance
// from the world origin. Assumes planar faces (as geometry::ConvexPolyhedron validates) with outward unit
// normals and offsets n_f·r = d_f.
// Compared with geometry::clip_by_plane (both parts, every face's wetted area and centroid, the section
// polygon, an exact local shift) this computes only what buoyancy needs.
#pragma once
#include <vector>

#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::hydro {

/// Per-shape constants: area [m^2] and centroid [m] (body frame) of every face, and the volume [m^3].
struct ShapeFaces {
  int num_faces = 0;
  double volume = 0.0;
  std::vector<double> area;
  std::vector<Vec3> centroid;
};

/// Builds the constants of one shape (allocates; call at set-up).
ShapeFaces shape_faces(const geometry::ConvexPolyhedron& body);

struct BodyPartBelow {
  double volume = 0.0;             ///< [m^3]
  Vec3 centroid = Vec3::Zero();    ///< [m], in the frame of `body` (undefined when volume == 0)
  double section_area = 0.0;       ///< area of the section by the plane [m^2]
};

/// The part of `body` (with its constants `faces`) where n·r <= d, |n| = 1, all in the body's frame. Vertices
/// with n·r − d <= 0 count as below. Allocation-free.
BodyPartBelow part_below(const geometry::ConvexPolyhedron& body, const ShapeFaces& faces, const Vec3& n, double d);

}  // namespace ridgedem::hydro
