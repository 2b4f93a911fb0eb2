// ridgedem/geometry/cgal/delaunay_2.hpp — the 2D Delaunay graph of a point set (CGAL).
//
// Provides, for each input point, its Delaunay neighbours (the generators whose Voronoi cells share an edge or a
// vertex with its own), as a compressed adjacency list with each neighbour list sorted ascending. Built with
// CGAL::Delaunay_triangulation_2 over the Epick kernel (exact in-circle/orientation predicates), so the graph is
// the exact Delaunay graph of the double coordinates; for cocircular quadruples one of the two diagonals appears,
// which only adds a bisector that touches the Voronoi cell in a single point. The Voronoi cell of point i is the
// intersection of the half-planes bounded by the bisectors of i and its Delaunay neighbours (Okabe et al. 2000,
// Spatial Tessellations, §2.2). Deterministic: the result depends only on the coordinates.
// The interface carries no CGAL type; CGAL stays inside geometry/cgal/.
#pragma once
#include <span>
#include <vector>

#include "core/types.hpp"

namespace ridgedem::geometry::cgal {

/// Delaunay neighbours in compressed form: neighbours of i are neighbour[offset[i] .. offset[i+1]).
struct DelaunayGraph {
  std::vector<int> offset;     ///< size n + 1
  std::vector<int> neighbour;  ///< size offset[n]; each list ascending
};

/// Delaunay graph of `points` (pairwise distinct; throws GeometryError on duplicates).
DelaunayGraph delaunay_graph(std::span<const Vec2> points);

}  // namespace ridgedem::geometry::cgal
