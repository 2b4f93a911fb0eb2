// ridgedem/hydro/submerged_part.cpp — the part of a body below a plane by pyramids over clipped faces (see the
// header).
#include "hydro/submerged_part.hpp"

#include <algorithm>
#include <array>

#include "geometry/mass_properties.hpp"
#include "hydro/prism_part_below.hpp"

namespace ridgedem::hydro {

namespace {

using geometry::ConvexPolyhedron;

/// Area along n [m^2] and centroid of the planar polygon p[0..m) (counter-clockwise about n); fan from p[0] in
/// coordinates relative to p[0].
inline void polygon_area_centroid(const Vec3* p, int m, const Vec3& n, double& area, Vec3& centroid) {
  double a2 = 0.0;
  Vec3 mom = Vec3::Zero();  // Σ 2 A_t (q1 + q2), relative to p[0]
  Vec3 q1 = p[1] - p[0];
  for (int k = 2; k < m; ++k) {
    const Vec3 q2 = p[k] - p[0];
    const double t = n.dot(q1.cross(q2));
    a2 += t;
    mom += t * (q1 + q2);
    q1 = q2;
  }
  area = 0.5 * a2;
  centroid = a2 != 0.0 ? Vec3(p[0] + mom / (3.0 * a2)) : p[0];
}

}  // namespace

ShapeFaces shape_faces(const ConvexPolyhedron& body) {
  ShapeFaces t;
  t.num_faces = body.num_faces();
  t.volume = geometry::volume(body);
  t.area.resize(t.num_faces);
  t.centroid.resize(t.num_faces);
  std::array<Vec3, ConvexPolyhedron::kMaxVertices> p;
  for (int f = 0; f < t.num_faces; ++f) {
    const int m = body.face_size(f);
    for (int k = 0; k < m; ++k) p[k] = body.vertex(body.face_vertex(f, k));
    polygon_area_centroid(p.data(), m, body.normal(f), t.area[f], t.centroid[f]);
  }
  t.prism = geometry::right_prism(body);
  return t;
}

BodyPartBelow part_below(const ConvexPolyhedron& body, const ShapeFaces& faces, const Vec3& n, double d) {
  BodyPartBelow out;
  if (faces.prism && prism_part_below(*faces.prism, n, d, out)) return out;
  return part_below_clipped(body, faces, n, d);
}

BodyPartBelow part_below_clipped(const ConvexPolyhedron& body, const ShapeFaces& faces, const Vec3& n, double d) {
  const int nv = body.num_vertices(), nf = body.num_faces();
  std::array<double, ConvexPolyhedron::kMaxVertices> s;
  for (int i = 0; i < nv; ++i) s[i] = n.dot(body.vertex(i)) - d;
  const Vec3 apex = d * n;  // the origin (centroid) projected onto the plane

  double vol3 = 0.0;           // 3 V_s
  Vec3 mom = Vec3::Zero();     // Σ 3 V_f (a + 3 c_f) → 12 ∫ r dV
  Vec3 area_vec = Vec3::Zero();  // Σ A_f n_f over the below parts
  std::array<Vec3, ConvexPolyhedron::kMaxVertices + 2> poly;
  for (int f = 0; f < nf; ++f) {
    const int m = body.face_size(f);
    int npos = 0, nneg = 0;
    for (int k = 0; k < m; ++k) {
      const double sk = s[body.face_vertex(f, k)];
      npos += sk > 0.0;
      nneg += sk < 0.0;
    }
    if (nneg == 0) continue;  // wholly above, or lying in the plane (zero height over the apex)
    double area;
    Vec3 c;
    if (npos == 0) {
      area = faces.area[f];
      c = faces.centroid[f];
    } else {
      int mb = 0;
      for (int k = 0; k < m; ++k) {
        const int i = body.face_vertex(f, k), j = body.face_vertex(f, k + 1 < m ? k + 1 : 0);
        if (s[i] <= 0.0) poly[mb++] = body.vertex(i);
        if ((s[i] < 0.0 && s[j] > 0.0) || (s[i] > 0.0 && s[j] < 0.0)) {
          // Canonical direction (below vertex → above vertex): both faces of the edge get the same point.
          const int lo = s[i] < 0.0 ? i : j, hi = s[i] < 0.0 ? j : i;
          const double t = s[lo] / (s[lo] - s[hi]);
          poly[mb++] = body.vertex(lo) + t * (body.vertex(hi) - body.vertex(lo));
        }
      }
      if (mb < 3) continue;
      polygon_area_centroid(poly.data(), mb, body.normal(f), area, c);
    }
    const Vec3& nf_ = body.normal(f);
    const double v3 = (body.offset(f) - nf_.dot(apex)) * area;  // 3 × pyramid volume
    vol3 += v3;
    mom += v3 * (apex + 3.0 * c);
    area_vec += area * nf_;
  }
  BodyPartBelow out;
  out.volume = vol3 > 0.0 ? vol3 / 3.0 : 0.0;
  out.centroid = vol3 > 0.0 ? Vec3(mom / (4.0 * vol3)) : apex;
  out.section_area = std::max(0.0, -n.dot(area_vec));
  return out;
}

}  // namespace ridgedem::hydro
