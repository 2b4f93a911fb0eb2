// ridgedem/geometry/cgal/delaunay_2.cpp — CGAL Delaunay_triangulation_2 behind an Eigen-only interface.
#include "geometry/cgal/delaunay_2.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace ridgedem::geometry::cgal {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Dt = CGAL::Delaunay_triangulation_2<K, Tds>;
}  // namespace

DelaunayGraph delaunay_graph(std::span<const Vec2> points) {
  const int n = static_cast<int>(points.size());
  std::vector<std::pair<K::Point_2, int>> in;
  in.reserve(n);
  for (int i = 0; i < n; ++i) in.emplace_back(K::Point_2(points[i].x(), points[i].y()), i);
  Dt dt;
  dt.insert(in.begin(), in.end());
  if (static_cast<int>(dt.number_of_vertices()) != n)
    throw GeometryError("Delaunay triangulation: " + std::to_string(n - static_cast<int>(dt.number_of_vertices())) +
                        " duplicate generator(s)");

  std::vector<int> degree(n, 0);
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * static_cast<std::size_t>(n));
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const int a = e->first->vertex(Dt::cw(e->second))->info();
    const int b = e->first->vertex(Dt::ccw(e->second))->info();
    edges.emplace_back(a, b);
    ++degree[a];
    ++degree[b];
  }
  DelaunayGraph g;
  g.offset.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) g.offset[i + 1] = g.offset[i] + degree[i];
  g.neighbour.resize(g.offset[n]);
  std::vector<int> fill(g.offset.begin(), g.offset.end() - 1);
  for (const auto& [a, b] : edges) {
    g.neighbour[fill[a]++] = b;
    g.neighbour[fill[b]++] = a;
  }
  for (int i = 0; i < n; ++i) std::sort(g.neighbour.begin() + g.offset[i], g.neighbour.begin() + g.offset[i + 1]);
  return g;
}

}  // namespace ridgedem::geometry::cgal
