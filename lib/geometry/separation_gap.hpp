// ridgedem/geometry/separation_gap.hpp — a lower bound on the distance between two convex polyhedra.
//
// For any unit vector n, the support gap g(n) = min_{v in B} n·v − max_{u in A} n·u is a lower bound on the
// Euclidean distance between A and B (every segment from A to B has length >= its projection on n). When
// g(n) > 0 the plane between the two supports separates them, and they stay apart while the sum of both bodies'
// largest point displacements stays below g(n). separation_gap() takes the best of a few candidate directions:
// the three coordinate axes (exactly the AABB gaps, free), the outward normal of a known separating face (the
// narrow phase's hint), and the line between the box centres. It is not the distance (that needs GJK), only a
// bound that is cheap and usually within a small factor of it. Used by contact/ to skip the narrow phase of
// pairs that cannot touch yet (contact/apart_certificate.hpp).
#pragma once
#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::geometry {

/// min over b's vertices of n·v minus max over a's vertices of n·u [m] (n a unit vector, a → b); > 0: apart.
double support_gap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Vec3& n);

/// Largest AABB gap along the coordinate axes [m] (> 0: the boxes, hence the bodies, are apart; <= 0: they
/// overlap or touch along every axis).
double box_gap(const Aabb& box_a, const Aabb& box_b);

/// The best of box_gap, the support gap along the outward normal of `separating_face` (A's faces 0 .. nA−1,
/// B's nA ..; −1: none) and along the line between the box centres [m]. box_a, box_b: a's and b's AABBs.
double separation_gap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Aabb& box_a, const Aabb& box_b,
                      int separating_face);

}  // namespace ridgedem::geometry
