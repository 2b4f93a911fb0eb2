// ridgedem/geometry/cgal/convex_hull_3.cpp — CGAL quickhull behind an Eigen-only interface.
#include "geometry/cgal/convex_hull_3.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <map>

namespace ridgedem::geometry::cgal {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using Mesh = CGAL::Surface_mesh<P3>;
}  // namespace

std::vector<std::array<int, 3>> convex_hull_triangles(std::span<const Vec3> points) {
  std::vector<std::array<int, 3>> tris;
  const int n = static_cast<int>(points.size());
  if (n < 4) return tris;
  std::vector<P3> pts;
  pts.reserve(n);
  for (const Vec3& p : points) pts.emplace_back(p.x(), p.y(), p.z());

  // Exact full-dimensionality test first: CGAL's hull of coplanar points is a polygon, which has no volume.
  int i1 = -1, i2 = -1;
  for (int i = 1; i < n && i1 < 0; ++i)
    if (pts[i] != pts[0]) i1 = i;
  if (i1 < 0) return tris;
  for (int i = 1; i < n && i2 < 0; ++i)
    if (!CGAL::collinear(pts[0], pts[i1], pts[i])) i2 = i;
  if (i2 < 0) return tris;
  bool solid = false;
  for (int i = 1; i < n && !solid; ++i) solid = CGAL::orientation(pts[0], pts[i1], pts[i2], pts[i]) != CGAL::COPLANAR;
  if (!solid) return tris;

  Mesh hull;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hull);

  // Map hull points back to input indices by exact coordinate equality (hull vertices are input points).
  std::map<std::array<double, 3>, int> index;
  for (int i = 0; i < n; ++i) index.emplace(std::array<double, 3>{points[i].x(), points[i].y(), points[i].z()}, i);
  for (auto f : hull.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(hull.halfedge(f), hull)) {
      const P3& p = hull.point(v);
      if (k < 3) t[k] = index.at({p.x(), p.y(), p.z()});
      ++k;
    }
    // convex_hull_3 into a polygon mesh yields triangles; guard anyway by fanning larger facets.
    if (k == 3) {
      tris.push_back(t);
    } else {
      std::vector<int> loop;
      for (auto v : CGAL::vertices_around_face(hull.halfedge(f), hull)) {
        const P3& p = hull.point(v);
        loop.push_back(index.at({p.x(), p.y(), p.z()}));
      }
      for (int j = 1; j + 1 < static_cast<int>(loop.size()); ++j) tris.push_back({loop[0], loop[j], loop[j + 1]});
    }
  }
  return tris;
}

}  // namespace ridgedem::geometry::cgal
