// ridgedem/geometry/plane_clip.hpp — split a convex polyhedron by a plane (used for buoyancy and drag).
// Exact (up to round-off): the parts are convex; their volume and centroid follow from the divergence theorem
// over the clipped faces plus the cut polygon. Allocation-free.
#pragma once
#include <array>

#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::geometry {

struct PlaneClip {
  double volume_below = 0.0, volume_above = 0.0;  ///< [m^3]; below = {x : n·x <= d}
  Vec3 centroid_below = Vec3::Zero(), centroid_above = Vec3::Zero();
  double cut_area = 0.0;                           ///< area of the section polygon [m^2]
  Vec3 cut_centroid = Vec3::Zero();
  /// Per face of the input: area [m^2] and centroid of the part of the face lying below the plane
  /// (for face-based drag on the wetted surface). Entries >= num_faces() are unused.
  std::array<double, ConvexPolyhedron::kMaxFaces> face_area_below{};
  std::array<Vec3, ConvexPolyhedron::kMaxFaces> face_centroid_below;
};

/// Splits `p` by the plane n·x = d (|n| = 1). Fully-below / fully-above polyhedra are handled exactly.
/// Vertices within 32 ulps × (body size + coordinate magnitude) of the plane count as lying on it (classified
/// once, so a plane through vertices, edges or a face gives an exact split, never slivers or NaN). Conventions
/// at the degenerate limits: a face lying in the plane belongs to both closed half-spaces (its full area is
/// reported in face_area_below) and is the cut polygon; a part of zero volume reports the whole body's centroid;
/// cut_centroid is the projection of the body's vertex mean onto the plane when the cut area is zero.
/// Cost: see bench/bench_overlap.cpp (ClipPrism).
void clip_by_plane(const ConvexPolyhedron& p, const Vec3& n, double d, PlaneClip& out);

}  // namespace ridgedem::geometry
