// ridgedem/geometry/cgal/convex_hull_3.hpp — exact-predicate 3D convex hull of a small point set (CGAL).
//
// Provides the boundary triangles of conv(points) as index triples into the input, counter-clockwise seen from
// outside. Uses CGAL::convex_hull_3 (quickhull) with the Epick kernel: orientation tests are exact (filtered
// predicates), so the combinatorics is correct for nearly-degenerate (noisy, nearly coplanar) input; coordinates
// are never altered. Used by the OBJ import to check convexity and to rebuild a repaired shape. Not for per-step
// paths (allocates). The interface carries no CGAL type; CGAL stays inside geometry/cgal/.
#pragma once
#include <array>
#include <span>
#include <vector>

#include "core/types.hpp"

namespace ridgedem::geometry::cgal {

/// Triangles of the convex hull of `points` (indices into `points`), oriented counter-clockwise seen from
/// outside. Returns an empty vector if fewer than four points are given or all points are coplanar (exact test),
/// i.e. the hull has no volume. Points must be pairwise distinct.
std::vector<std::array<int, 3>> convex_hull_triangles(std::span<const Vec3> points);

}  // namespace ridgedem::geometry::cgal
