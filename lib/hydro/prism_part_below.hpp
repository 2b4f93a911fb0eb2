// ridgedem/hydro/prism_part_below.hpp — the part of a right prism below a plane in closed form, when the plane
// crosses only its lateral faces (the flat-ice case of hydro::Buoyancy): a truncated prism whose volume, centroid
// and section follow from the base polygon's area and second moments. Derivation: MODEL.md §5.
#pragma once
#include "geometry/right_prism.hpp"
#include "hydro/submerged_part.hpp"

namespace ridgedem::hydro {

/// The part of prism P where n·r <= d (|n| = 1, P's frame), if every vertex of P's lower end (the end n points
/// away from) has n·r − d <= 0 and every vertex of its upper end has n·r − d >= 0: then fills `out` and returns
/// true. Otherwise (an end face crosses the plane, the prism is dry or submerged, n ⟂ axis) returns false and
/// leaves `out` alone. Allocation-free, O(1) unless the plane passes near an end's vertices (then O(m)).
bool prism_part_below(const geometry::RightPrism& P, const Vec3& n, double d, BodyPartBelow& out);

}  // namespace ridgedem::hydro
