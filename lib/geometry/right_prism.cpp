// ridgedem/geometry/right_prism.cpp — right-prism recognition and base moments (see the header).
#include "geometry/right_prism.hpp"

#include <cmath>
#include <limits>

namespace ridgedem::geometry {

namespace {

/// Checks faces f0 (base) and f1 (top) of p as the ends of a right prism; fills `out` on success.
bool try_ends(const ConvexPolyhedron& p, int f0, int f1, double rel_tol, double tol, RightPrism& out) {
  const int m = p.face_size(f0);
  Vec3 a = p.normal(f1) - p.normal(f0);
  const double an = a.norm();
  if (!(an > 0.0)) return false;
  a /= an;
  // Every other face parallel to the axis.
  for (int f = 0; f < p.num_faces(); ++f)
    if (f != f0 && f != f1 && std::abs(p.normal(f).dot(a)) > rel_tol) return false;
  // Base and top planar across the axis; L = distance between their planes.
  double t0 = 0.0, t1 = 0.0;
  for (int k = 0; k < m; ++k) {
    t0 += a.dot(p.vertex(p.face_vertex(f0, k)));
    t1 += a.dot(p.vertex(p.face_vertex(f1, k)));
  }
  t0 /= m;
  t1 /= m;
  const double L = t1 - t0;
  if (!(L > tol)) return false;
  for (int k = 0; k < m; ++k) {
    if (std::abs(a.dot(p.vertex(p.face_vertex(f0, k))) - t0) > tol) return false;
    if (std::abs(a.dot(p.vertex(p.face_vertex(f1, k))) - t1) > tol) return false;
  }
  // The top is the base moved by L along the axis: a one-to-one match of vertices.
  std::array<bool, RightPrism::kMaxBase> used{};
  for (int k = 0; k < m; ++k) {
    const Vec3 b = p.vertex(p.face_vertex(f0, k)) + L * a;
    int hit = -1;
    for (int j = 0; j < m && hit < 0; ++j)
      if (!used[j] && (p.vertex(p.face_vertex(f1, j)) - b).norm() <= tol) hit = j;
    if (hit < 0) return false;
    used[hit] = true;
  }
  // Frame: e1 from the coordinate axis least aligned with a.
  Vec3 c = Vec3::UnitX();
  if (std::abs(a.y()) < std::abs(a.dot(c))) c = Vec3::UnitY();
  if (std::abs(a.z()) < std::abs(a.dot(c))) c = Vec3::UnitZ();
  const Vec3 e1 = (c - a.dot(c) * a).normalized();
  const Vec3 e2 = a.cross(e1);
  // Base loop, counter-clockwise about +a: the base face's loop (counter-clockwise about its outward normal −a)
  // reversed.
  RightPrism r;
  r.axis = a;
  r.e1 = e1;
  r.e2 = e2;
  r.length = L;
  r.m = m;
  for (int k = 0; k < m; ++k) {
    const Vec3& v = p.vertex(p.face_vertex(f0, m - 1 - k));
    r.base[k] = Vec2(e1.dot(v), e2.dot(v));
  }
  // Area centroid by Green's theorem (fan about the first vertex, for round-off), then moments about it.
  double a2 = 0.0;
  Vec2 mom = Vec2::Zero();
  for (int k = 1; k + 1 < m; ++k) {
    const Vec2 q1 = r.base[k] - r.base[0], q2 = r.base[k + 1] - r.base[0];
    const double t = q1.x() * q2.y() - q1.y() * q2.x();
    a2 += t;
    mom += t * (q1 + q2);
  }
  if (!(a2 > 0.0)) return false;
  const Vec2 cen = r.base[0] + mom / (3.0 * a2);
  for (int k = 0; k < m; ++k) r.base[k] -= cen;
  // Polygon moments by Green's theorem over the edges (e.g. Steger 1996, "On the calculation of arbitrary
  // moments of polygons", TU München FGBV-96-05): with c_k = u_k v_{k+1} − u_{k+1} v_k,
  // A = Σ c_k / 2, ∫u² = Σ c_k (u_k² + u_k u_{k+1} + u_{k+1}²) / 12, ∫v² likewise,
  // ∫uv = Σ c_k (2 u_k v_k + u_k v_{k+1} + u_{k+1} v_k + 2 u_{k+1} v_{k+1}) / 24.
  double A2 = 0.0, s11 = 0.0, s12 = 0.0, s22 = 0.0, rad2 = 0.0;
  for (int k = 0; k < m; ++k) {
    const Vec2& w0 = r.base[k];
    const Vec2& w1 = r.base[k + 1 < m ? k + 1 : 0];
    const double ck = w0.x() * w1.y() - w1.x() * w0.y();
    A2 += ck;
    s11 += ck * (w0.x() * w0.x() + w0.x() * w1.x() + w1.x() * w1.x());
    s22 += ck * (w0.y() * w0.y() + w0.y() * w1.y() + w1.y() * w1.y());
    s12 += ck * (2.0 * w0.x() * w0.y() + w0.x() * w1.y() + w1.x() * w0.y() + 2.0 * w1.x() * w1.y());
    rad2 = std::max(rad2, w0.squaredNorm());
  }
  r.area = 0.5 * A2;
  r.j11 = s11 / 12.0;
  r.j22 = s22 / 12.0;
  r.j12 = s12 / 24.0;
  r.radius = std::sqrt(rad2);
  r.centre = cen.x() * e1 + cen.y() * e2 + 0.5 * (t0 + t1) * a;
  out = r;
  return true;
}

}  // namespace

std::optional<RightPrism> right_prism(const ConvexPolyhedron& p, double rel_tol) {
  const int nv = p.num_vertices(), nf = p.num_faces();
  // A prism over an m-gon: 2m vertices, m + 2 faces.
  if (nv % 2 != 0 || nv / 2 < 3 || nv / 2 > RightPrism::kMaxBase || nf != nv / 2 + 2) return std::nullopt;
  const int m = nv / 2;
  const double tol = rel_tol * p.diameter();
  RightPrism r;
  for (int f0 = 0; f0 < nf; ++f0) {
    if (p.face_size(f0) != m) continue;
    for (int f1 = 0; f1 < nf; ++f1) {
      if (f1 == f0 || p.face_size(f1) != m) continue;
      if ((p.normal(f0) + p.normal(f1)).norm() > rel_tol) continue;  // not opposite
      // The first opposite pair in face order that passes is (base, top); the axis points from base to top.
      if (try_ends(p, f0, f1, rel_tol, tol, r)) return r;
    }
  }
  return std::nullopt;
}

}  // namespace ridgedem::geometry
