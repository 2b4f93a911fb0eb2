// ridgedem/geometry/plane_clip.cpp — split a convex polyhedron by a plane (buoyancy, wetted faces for drag).
//
// Method (exact up to round-off): every face polygon is split by the plane (Sutherland & Hodgman 1974, one
// pass per face giving both sides); volumes and first moments follow from the divergence theorem as a fan of
// tetrahedra whose common apex lies ON the cutting plane, so the cut polygon itself contributes nothing to
// either part and the two parts add up to the whole to round-off. The cut polygon's area and centroid are
// integrated from its boundary, the on-plane edges of the below-part faces taken in reverse, which needs no
// ordering of the section points.
// Robustness: vertices are classified once, with a tolerance relative to the body size and its distance
// from the origin (the round-off of posed coordinates); a vertex within it is ON the plane and belongs to
// both sides. A face lying in the plane (all vertices on it) belongs to both closed half-spaces: its full
// area is reported as wetted, and it is the cut polygon.
// Work is done in coordinates relative to a local origin on a coarse binary grid, so the shift is exact.
#include "geometry/plane_clip.hpp"

#include <cmath>
#include <limits>

#include "geometry/exact_shift.hpp"

namespace ridgedem::geometry {

namespace {

// On-plane tolerance in units of double round-off times (body size + distance from the world origin).
constexpr double kOnPlaneUlps = 32.0;

// Sums over a planar polygon q[0..m) lying in a plane with unit normal n, relative to `apex`: twice its area
// (signed along n), six times its first moment of area, and six times the volume and 24 times the first moment
// of the pyramid from the apex over it (volume A h / 3, centroid at 3/4 of the way to the polygon centroid,
// h = n·(q0 − apex)).
struct PolygonSums {
  double vol6 = 0.0;
  Vec3 mom24 = Vec3::Zero();
  double area2 = 0.0;
  Vec3 amom6 = Vec3::Zero();
};

void polygon_sums(const Vec3* q, int m, const Vec3& apex, const Vec3& n, PolygonSums& s) {
  if (m < 3) return;
  const Vec3 p0 = q[0] - apex;
  double a2 = 0.0;
  Vec3 q6 = Vec3::Zero();
  Vec3 e1 = q[1] - q[0];
  for (int k = 2; k < m; ++k) {
    const Vec3 e2 = q[k] - q[0];
    const double t = n.dot(e1.cross(e2));
    a2 += t;
    q6 += t * (e1 + e2);
    e1 = e2;
  }
  q6 += (3.0 * a2) * p0;
  const double h = n.dot(p0);
  s.vol6 += a2 * h;
  s.mom24 += h * q6;
  s.area2 += a2;
  s.amom6 += q6;
}

}  // namespace

void clip_by_plane(const ConvexPolyhedron& p, const Vec3& n, double d, PlaneClip& out) {
  const int nv = p.num_vertices(), nf = p.num_faces();
  out.volume_below = out.volume_above = out.cut_area = 0.0;
  out.centroid_below = out.centroid_above = out.cut_centroid = Vec3::Zero();
  for (int f = 0; f < nf; ++f) {  // entries >= num_faces() are unused (plane_clip.hpp)
    out.face_area_below[f] = 0.0;
    out.face_centroid_below[f].setZero();
  }
  if (nv == 0) return;

  // Local frame: exact shift to a grid point near the vertex mean.
  Vec3 mean = Vec3::Zero();
  double mag = 0.0;
  for (int i = 0; i < nv; ++i) {
    mean += p.vertex(i);
    mag = std::max(mag, p.vertex(i).cwiseAbs().maxCoeff());
  }
  mean /= nv;
  const Vec3 o = detail::exact_shift_origin(mean, mag);
  std::array<Vec3, ConvexPolyhedron::kMaxVertices> v;
  double radius = 0.0;
  for (int i = 0; i < nv; ++i) {
    v[i] = p.vertex(i) - o;
    radius = std::max(radius, v[i].cwiseAbs().maxCoeff());
  }
  const double dl = d - n.dot(o);  // plane offset in the local frame
  const double eps = kOnPlaneUlps * std::numeric_limits<double>::epsilon() * (2.0 * radius + mag + std::abs(d));

  std::array<double, ConvexPolyhedron::kMaxVertices> s;
  std::array<signed char, ConvexPolyhedron::kMaxVertices> cls;
  for (int i = 0; i < nv; ++i) {
    s[i] = n.dot(v[i]) - dl;
    cls[i] = s[i] > eps ? 1 : (s[i] < -eps ? -1 : 0);
  }
  // Apex of every tetrahedron: the local origin projected onto the plane.
  const Vec3 apex = dl * n;

  PolygonSums below, above;
  double cut_area2 = 0.0;  // 2 × cut area along n (from the reversed on-plane edges)
  Vec3 cut_mom6 = Vec3::Zero();
  int coplanar_face = -1;

  // Scratch polygons: a convex face of k vertices gives at most k + 1 per side.
  constexpr int kMaxPoly = ConvexPolyhedron::kMaxVertices + 2;
  std::array<Vec3, kMaxPoly> qb, qa;
  std::array<bool, kMaxPoly> onb;

  for (int f = 0; f < nf; ++f) {
    const int m = p.face_size(f);
    int mb = 0, ma = 0, npos = 0, nneg = 0;
    for (int k = 0; k < m; ++k) {
      const int c = cls[p.face_vertex(f, k)];
      npos += c > 0;
      nneg += c < 0;
    }
    const Vec3& nf_ = p.normal(f);
    if (npos == 0 && nneg == 0) {
      // Face lying in the plane: in both closed half-spaces, no volume about an on-plane apex; the section.
      coplanar_face = f;
      for (int k = 0; k < m; ++k) qb[k] = v[p.face_vertex(f, k)];
      PolygonSums fs;
      polygon_sums(qb.data(), m, apex, nf_, fs);
      out.face_area_below[f] = 0.5 * fs.area2;
      out.face_centroid_below[f] = fs.area2 != 0.0 ? Vec3(o + apex + fs.amom6 / (3.0 * fs.area2)) : Vec3(o + qb[0]);
      continue;
    }
    for (int k = 0; k < m; ++k) {
      const int i = p.face_vertex(f, k), j = p.face_vertex(f, (k + 1) % m);
      if (cls[i] <= 0) { qb[mb] = v[i]; onb[mb++] = cls[i] == 0; }
      if (cls[i] >= 0) qa[ma++] = v[i];
      if ((cls[i] < 0 && cls[j] > 0) || (cls[i] > 0 && cls[j] < 0)) {
        // Canonical direction (below vertex → above vertex) so both faces of the edge get the same point.
        const int in = cls[i] < 0 ? i : j, outv = cls[i] < 0 ? j : i;
        const double t = s[in] / (s[in] - s[outv]);
        const Vec3 x = v[in] + t * (v[outv] - v[in]);
        qb[mb] = x; onb[mb++] = true;
        qa[ma++] = x;
      }
    }
    if (nneg > 0 && mb >= 3) {
      PolygonSums fs;
      polygon_sums(qb.data(), mb, apex, nf_, fs);
      below.vol6 += fs.vol6;
      below.mom24 += fs.mom24;
      out.face_area_below[f] = 0.5 * fs.area2;
      out.face_centroid_below[f] =
          fs.area2 != 0.0 ? Vec3(o + apex + fs.amom6 / (3.0 * fs.area2)) : Vec3(o + qb[0]);
      // Boundary of the cut polygon: on-plane edges of this face, reversed (cut normal n, outward of below).
      for (int k = 0; k < mb; ++k) {
        const int k1 = (k + 1) % mb;
        if (onb[k] && onb[k1]) {
          const Vec3 pa = qb[k1] - apex, pb = qb[k] - apex;
          const double a2 = n.dot(pa.cross(pb));
          cut_area2 += a2;
          cut_mom6 += a2 * (pa + pb);
        }
      }
    }
    if (npos > 0 && ma >= 3) {
      PolygonSums fs;
      polygon_sums(qa.data(), ma, apex, nf_, fs);
      above.vol6 += fs.vol6;
      above.mom24 += fs.mom24;
    }
  }

  out.volume_below = below.vol6 / 6.0;
  out.volume_above = above.vol6 / 6.0;
  const double vtot6 = below.vol6 + above.vol6;
  const Vec3 whole = vtot6 > 0.0 ? Vec3(o + apex + (below.mom24 + above.mom24) / (4.0 * vtot6)) : Vec3(mean);
  out.centroid_below = below.vol6 > 0.0 ? Vec3(o + apex + below.mom24 / (4.0 * below.vol6)) : whole;
  out.centroid_above = above.vol6 > 0.0 ? Vec3(o + apex + above.mom24 / (4.0 * above.vol6)) : whole;
  if (out.volume_below < 0.0) out.volume_below = 0.0;  // only from round-off on a vanishing part
  if (out.volume_above < 0.0) out.volume_above = 0.0;

  if (coplanar_face >= 0) {
    // The section is a face of the body (its outward normal is ±n); take it directly.
    out.cut_area = std::abs(out.face_area_below[coplanar_face]);
    out.cut_centroid = out.face_centroid_below[coplanar_face];
  } else if (cut_area2 > 0.0) {
    out.cut_area = 0.5 * cut_area2;
    out.cut_centroid = o + apex + cut_mom6 / (3.0 * cut_area2);
  } else {
    out.cut_centroid = o + apex;
  }
}

}  // namespace ridgedem::geometry
