// verification/geometry/random_polyhedra.hpp — test shapes for the clip and overlap rungs (and bench_overlap).
//
// Provides: random rotations; "rubble" = convex hull of random points on an ellipsoid (brute-force hull: a
// triangle of three points is a face iff every other point lies strictly on one side of its plane, which is
// exact enough for points in general position and needs no library); a hexagon-like floe prism and the mirror
// image of it across one of its vertical faces (the neighbour in a 2D Voronoi floe: shared face, coplanar top
// and bottom); and the regular frustum of a hexagon (slanted sides, top area != bottom area).
// Test-support only; allocates freely.
#pragma once
#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "geometry/convex_polyhedron.hpp"

namespace ridgedem::testing {

inline Quat random_rotation(Rng& rng) {
  // Uniform on SO(3): normalised 4D Gaussian via Box-Muller.
  double g[4];
  for (int k = 0; k < 4; k += 2) {
    const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    g[k] = r * std::cos(2.0 * M_PI * u2);
    g[k + 1] = r * std::sin(2.0 * M_PI * u2);
  }
  return Quat(g[0], g[1], g[2], g[3]).normalized();
}

/// Convex hull of `n` (6..18) random points on the ellipsoid with semi-axes `axes`, centred at the origin.
inline geometry::ConvexPolyhedron random_rubble(Rng& rng, int n, const Vec3& axes) {
  std::vector<Vec3> p(n);
  for (auto& x : p) {
    Vec3 d;
    do {
      d = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    } while (d.squaredNorm() > 1.0 || d.squaredNorm() < 1e-2);
    x = axes.cwiseProduct(d.normalized());
  }
  std::vector<std::vector<int>> faces;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        const Vec3 nrm = (p[j] - p[i]).cross(p[k] - p[i]);
        int pos = 0, neg = 0;
        for (int m = 0; m < n; ++m) {
          if (m == i || m == j || m == k) continue;
          const double s = nrm.dot(p[m] - p[i]);
          pos += s > 0.0;
          neg += s < 0.0;
        }
        if (pos == 0 && neg == n - 3) faces.push_back({i, j, k});
        if (neg == 0 && pos == n - 3) faces.push_back({i, k, j});
      }
  return geometry::ConvexPolyhedron::from_faces(p, faces, "rubble");
}

/// Polygon of a hexagon-like Voronoi cell: regular hexagon of circumradius r, vertices jittered by up to
/// `jitter`·r (small enough to stay convex), with its first edge (vertices 0, 1) on the line x = xs.
inline std::vector<Vec2> floe_polygon(Rng& rng, double r, double jitter) {
  std::vector<Vec2> poly(6);
  for (int k = 0; k < 6; ++k) {
    const double a = M_PI / 3.0 * k - M_PI / 6.0;
    poly[k] = Vec2(r * std::cos(a), r * std::sin(a)) + r * jitter * Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1));
  }
  // Make vertices 0 and 1 share the x coordinate so the first edge is the vertical face x = xs.
  poly[1].x() = poly[0].x();
  return poly;
}

/// Mirror image of `poly` across the line through poly[0], poly[1] (the neighbour cell), counter-clockwise,
/// with the shared edge's vertices copied bit for bit.
inline std::vector<Vec2> mirror_polygon(const std::vector<Vec2>& poly) {
  const Vec2 a = poly[0], b = poly[1];
  const Vec2 t = (b - a).normalized();
  std::vector<Vec2> m(poly.size());
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec2 d = poly[k] - a;
    m[k] = a + 2.0 * d.dot(t) * t - d;
  }
  m[0] = a;
  m[1] = b;
  // Reflection reverses orientation: reverse the order to restore counter-clockwise.
  return std::vector<Vec2>(m.rbegin(), m.rend());
}

/// Frustum of a regular hexagon: bottom circumradius r0 at z0, top circumradius r1 at z1.
inline geometry::ConvexPolyhedron hex_frustum(double r0, double r1, double z0, double z1) {
  std::vector<Vec3> v;
  for (int k = 0; k < 6; ++k) v.emplace_back(r0 * std::cos(M_PI / 3 * k), r0 * std::sin(M_PI / 3 * k), z0);
  for (int k = 0; k < 6; ++k) v.emplace_back(r1 * std::cos(M_PI / 3 * k), r1 * std::sin(M_PI / 3 * k), z1);
  std::vector<std::vector<int>> f = {{5, 4, 3, 2, 1, 0}, {6, 7, 8, 9, 10, 11}};
  for (int k = 0; k < 6; ++k) f.push_back({k, (k + 1) % 6, 6 + (k + 1) % 6, 6 + k});
  return geometry::ConvexPolyhedron::from_faces(v, f, "frustum");
}

inline geometry::ConvexPolyhedron posed(const geometry::ConvexPolyhedron& p, const Vec3& x, const Quat& q) {
  return p.transformed(Pose{x, q});
}

/// p rotated by angle `h` about `axis` (unit) through the point `c`.
inline geometry::ConvexPolyhedron rotated_about(const geometry::ConvexPolyhedron& p, const Vec3& c,
                                                const Vec3& axis, double h) {
  const Quat q(Eigen::AngleAxisd(h, axis));
  return p.transformed(Pose{c - q * c, q});
}

inline geometry::ConvexPolyhedron translated(geometry::ConvexPolyhedron p, const Vec3& t) {
  p.translate(t);
  return p;
}

}  // namespace ridgedem::testing
