// ridgedem/contact/periodic_image.hpp — the narrow phase against a periodic image of a body.
//
// With periodic boundaries (broad_phase.hpp, set_periodic_y) a candidate pairs body i with the copy of body j
// translated by a constant world offset (shift · W e_y). Positions are never wrapped, so the copy is made on the
// fly: j's posed shape and AABB translated by the offset. The overlap of i with that copy is exactly the overlap
// of the two bodies "placed without the seam", and the force law then uses x_j + offset as j's centroid, so the
// force on i and the torque on j (about the image's centroid, equal to the torque about j's own centroid for the
// translated force system) are those of the unwrapped pair. Allocation-free (ConvexPolyhedron has inline storage).
#pragma once
#include <cstdint>

#include "geometry/overlap.hpp"
#include "geometry/posed_shapes.hpp"

namespace ridgedem::contact {

/// Overlap of body i with body j translated by `offset` [m]: false (and `ov` untouched) if the AABBs are apart,
/// else runs geometry::overlap with the pair's hint and returns true.
inline bool overlap_with_image(const geometry::PosedShapes& shapes, std::int32_t i, std::int32_t j,
                               const Vec3& offset, geometry::Overlap& ov, geometry::OverlapHint* hint) {
  geometry::Aabb bj = shapes.aabb[j];
  bj.lo += offset;
  bj.hi += offset;
  if (!shapes.aabb[i].overlaps(bj)) return false;
  geometry::ConvexPolyhedron image = shapes.world[j];
  image.translate(offset);
  geometry::overlap(shapes.world[i], image, shapes.aabb[i], bj, ov, hint);  // bj = image.aabb(): rounding is monotone
  return true;
}

}  // namespace ridgedem::contact
