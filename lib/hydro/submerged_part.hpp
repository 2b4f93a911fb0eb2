// ridgedem/hydro/submerged_part.hpp — volume, centroid and section area of the part of a convex body below a
// plane, in the body frame from per-shape precomputed face data (divergence theorem with an apex on the plane;
// only the faces the plane crosses are clipped; a right prism the plane crosses only through its lateral faces in
// closed form, hydro/prism_part_below.hpp). The fast path of hydro::Buoyancy; MODEL.md §5.
// Body-frame coordinates keep the round-off relative to the particle, not to its distance from the origin.
#pragma once
#include <optional>
#include <vector>

#include "geometry/convex_polyhedron.hpp"
#include "geometry/right_prism.hpp"

namespace ridgedem::hydro {

/// Per-shape constants: area [m^2] and centroid [m] (body frame) of every face, and the volume [m^3]; the
/// right-prism form where the shape is one (detected from its vertices, geometry/right_prism.hpp).
struct ShapeFaces {
  int num_faces = 0;
  double volume = 0.0;
  std::vector<double> area;
  std::vector<Vec3> centroid;
  std::optional<geometry::RightPrism> prism;
};

/// Builds the constants of one shape, prism detection included (allocates; call at set-up).
ShapeFaces shape_faces(const geometry::ConvexPolyhedron& body);

struct BodyPartBelow {
  double volume = 0.0;             ///< [m^3]
  Vec3 centroid = Vec3::Zero();    ///< [m], in the frame of `body` (undefined when volume == 0)
  double section_area = 0.0;       ///< area of the section by the plane [m^2]
};

/// The part of `body` (with its constants `faces`) where n·r <= d, |n| = 1, all in the body's frame. Vertices
/// with n·r − d <= 0 count as below. A right prism whose ends lie on either side of the plane takes the closed
/// form (prism_part_below), everything else part_below_clipped. Allocation-free.
BodyPartBelow part_below(const geometry::ConvexPolyhedron& body, const ShapeFaces& faces, const Vec3& n, double d);

/// part_below by clipping faces only (no closed form), for any convex body. Allocation-free.
BodyPartBelow part_below_clipped(const geometry::ConvexPolyhedron& body, const ShapeFaces& faces, const Vec3& n,
                                 double d);

}  // namespace ridgedem::hydro
