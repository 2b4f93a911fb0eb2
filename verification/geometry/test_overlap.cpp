// Rung `geometry` — convex–convex overlap (geometry::overlap): V, centroid, S = ∂V/∂x_A, rotational moments.
//
// Claims and references:
//  1. Two axis-aligned boxes: I is the box of the interval intersections (closed form V, centroid), and
//     S = Σ over the faces of I on ∂A of A_f n_f (MODEL.md §4.2).
//  2. Exactness: for random rotated pairs of every contact type (face–face, edge–face, vertex–face, edge–edge,
//     deep) of rubble (hulls of 12 random points), boxes and floe prisms, V and the centroid agree with an
//     independent exact oracle: CGAL::halfspace_intersection_3 on the 2 × F face planes with the exact-
//     constructions kernel (Epeck), then the exact volume and first moment of the resulting polytope.
//  3. Derivatives: S equals the central difference of V under translation of A; the rotational derivatives
//     ∂V/∂θ_A = moment_a + (c − p_A) × S and ∂V/∂θ_B = moment_b − (c − p_B) × S (overlap.hpp) equal central
//     differences of V under small rotations of A about p_A and of B about p_B.
//  4. Degeneracies: neighbour floe prisms and hexagonal frusta sharing top and bottom planes (coplanar faces:
//     S must equal the central difference of V, whose one-sided derivatives differ; frusta make top and bottom
//     areas differ so that a wrong split fails), touching faces/edges/vertices (V = 0), identical bodies
//     (V = vol, S = 0), containment (V = vol of the inner body, S = 0 when strictly inside), overlaps of 1e-12
//     of a particle volume (V ≥ 0, finite, close to the closed form), symmetry V(A,B) = V(B,A),
//     S(A,B) = −S(B,A), never NaN, and the temporal-coherence hint: the separating face never hides a
//     contact, and a stored first cut (any face of B, cutting or not) reproduces the result without the hint
//     to round-off, coplanar faces included.
// Tolerances and why:
//  - closed forms (1) and the oracle (2): V to 1e-9 of the particle volume and the centroid to 1e-9 L, the
//    acceptance stated for the contact narrow phase; the algorithm is exact up to round-off (~1e-15), so any
//    combinatorial error (a missed or doubled face) fails by orders of magnitude.
//  - S by central differences (3): within a combinatorial cell V is a cubic polynomial of the translation, so
//    the central difference with step h has error h²V'''/6. With h = 1e-4 × min(δ, 0.01 L), δ = V/|S| the mean
//    depth, the relative truncation error is ~1e-8, and round-off (ε·L·|S| in V, over h) is ~1e4 ε L/δ ≤ 1e-7
//    for depths δ ≥ 1e-4 L (the cap at 0.01 L serves deep, nearly contained pairs, where |S| ≪ V/L);
//    tolerance 1e-6 relative to |S|.
//  - rotations (3): step = (translation step)/L rad, so the surface moves by ≤ 1e-4 δ; truncation ~1e-8,
//    round-off as above; compared relative to |S|·L (the natural torque scale; the torque itself may vanish by
//    symmetry), tolerance 1e-6.
//  - coplanar faces (4): V has a kink; the one-sided pieces are quadratic for frusta, so the central difference
//    errs by O(h/L); h = 1e-8 L gives ~1e-8 relative (round-off ε/1e-8 ~ 1e-8 too); tolerance 1e-6 relative to
//    |S|, while a wrong split of the coplanar areas errs by A_top/2 or A_bot/2 ≳ 0.1 |S|.
//  - symmetry and the hint: round-off of two clipping orders, kAccumulated (1e-12) × L³ for V and × L² for S.
//  - 1e-12 overlaps: the depth itself (a difference of coordinates O(L)) carries a relative error ~ε L/δ ~ 1e-4;
//    tolerance 1e-3 relative to the closed form.
#include <CGAL/Convex_hull_3/dual/halfspace_intersection_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "common/tolerance.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/overlap.hpp"
#include "random_polyhedra.hpp"

using namespace ridgedem;
using namespace ridgedem::geometry;
using verify::kAccumulated;

namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;

struct ExactResult {
  bool ok = false;
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
};

// Exact oracle: I = ∩ of the negative sides of the face planes of a and b (each plane through three vertices of
// its face, CCW from outside, so the body is on the negative side), built by CGAL's dual convex hull about an
// interior point, then exact volume and first moment by a tetrahedral fan.
ExactResult exact_overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Vec3& interior) {
  std::vector<EK::Plane_3> planes;
  for (const ConvexPolyhedron* p : {&a, &b})
    for (int f = 0; f < p->num_faces(); ++f) {
      EK::Point_3 q[3];
      for (int k = 0; k < 3; ++k) {
        const Vec3& v = p->vertex(p->face_vertex(f, k));
        q[k] = EK::Point_3(v.x(), v.y(), v.z());
      }
      planes.emplace_back(q[0], q[1], q[2]);
    }
  const EK::Point_3 o(interior.x(), interior.y(), interior.z());
  for (const auto& pl : planes)
    if (!pl.has_on_negative_side(o)) return {};
  CGAL::Surface_mesh<EK::Point_3> mesh;
  CGAL::halfspace_intersection_3(planes.begin(), planes.end(), mesh, boost::make_optional(o));
  EK::FT vol = 0, mx = 0, my = 0, mz = 0;
  for (auto f : mesh.faces()) {
    std::vector<EK::Point_3> pts;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) pts.push_back(mesh.point(v));
    for (std::size_t k = 1; k + 1 < pts.size(); ++k) {
      const EK::FT t = CGAL::volume(o, pts[0], pts[k], pts[k + 1]);
      vol += t;
      mx += t * (o.x() + pts[0].x() + pts[k].x() + pts[k + 1].x());
      my += t * (o.y() + pts[0].y() + pts[k].y() + pts[k + 1].y());
      mz += t * (o.z() + pts[0].z() + pts[k].z() + pts[k + 1].z());
    }
  }
  ExactResult r;
  r.ok = true;
  r.volume = std::abs(CGAL::to_double(CGAL::exact(vol)));
  const EK::FT v4 = 4 * vol;
  r.centroid = Vec3(CGAL::to_double(CGAL::exact(mx / v4)), CGAL::to_double(CGAL::exact(my / v4)),
                    CGAL::to_double(CGAL::exact(mz / v4)));
  return r;
}

void require_finite(const Overlap& o) {
  REQUIRE(std::isfinite(o.volume));
  REQUIRE(o.volume >= 0.0);
  REQUIRE(o.centroid.allFinite());
  REQUIRE(o.area_vector.allFinite());
  REQUIRE(o.moment_a.allFinite());
  REQUIRE(o.moment_b.allFinite());
}

double vol_of(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  Overlap o;
  overlap(a, b, o);
  return o.volume;
}

// Symmetry V(A,B) = V(B,A), S(A,B) = −S(B,A), moment_a(A,B) = moment_b(B,A) (to round-off).
void require_symmetric(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Overlap& ab, double L) {
  Overlap ba;
  overlap(b, a, ba);
  require_finite(ba);
  REQUIRE(std::abs(ab.volume - ba.volume) <= kAccumulated * L * L * L);
  REQUIRE((ab.area_vector + ba.area_vector).norm() <= kAccumulated * L * L);
  REQUIRE((ab.moment_a - ba.moment_b).norm() <= kAccumulated * L * L * L);
  if (ab.volume > 0.0) REQUIRE((ab.centroid - ba.centroid).norm() <= kAccumulated * L);
}

// ---- contact-type construction -------------------------------------------------------------------------------

struct Feature {
  Vec3 point;      ///< vertex, edge midpoint or face centroid
  Vec3 direction;  ///< unit direction in the interior of the feature's normal cone (outward)
};

Feature face_feature(const ConvexPolyhedron& p, int f) {
  Vec3 c = Vec3::Zero();
  for (int k = 0; k < p.face_size(f); ++k) c += p.vertex(p.face_vertex(f, k));
  return {c / p.face_size(f), p.normal(f)};
}
Feature vertex_feature(const ConvexPolyhedron& p, int v) {
  Vec3 d = Vec3::Zero();
  for (int f = 0; f < p.num_faces(); ++f)
    for (int k = 0; k < p.face_size(f); ++k)
      if (p.face_vertex(f, k) == v) d += p.normal(f);
  return {p.vertex(v), d.normalized()};
}
Feature edge_feature(const ConvexPolyhedron& p, int f, int k) {
  const int u = p.face_vertex(f, k), w = p.face_vertex(f, (k + 1) % p.face_size(f));
  Vec3 d = p.normal(f);
  for (int g = 0; g < p.num_faces(); ++g)
    for (int m = 0; m < p.face_size(g); ++m)
      if (p.face_vertex(g, m) == w && p.face_vertex(g, (m + 1) % p.face_size(g)) == u) d += p.normal(g);
  return {0.5 * (p.vertex(u) + p.vertex(w)), d.normalized()};
}

enum class Contact { kFaceFace, kEdgeFace, kVertexFace, kEdgeEdge, kDeep };

ConvexPolyhedron random_shape(Rng& rng, int kind) {
  if (kind == 0) return testing::random_rubble(rng, 12, Vec3(0.5, 0.35, 0.25));
  if (kind == 1)
    return ConvexPolyhedron::box(Vec3(rng.uniform(0.2, 0.5), rng.uniform(0.2, 0.5), rng.uniform(0.1, 0.3)));
  return ConvexPolyhedron::prism(testing::floe_polygon(rng, 0.5, 0.1), -0.2, 0.2);
}

// Poses b so that its feature (of the given type) penetrates a's feature by depth delta.
// With fixed_delta, `delta` is taken as given (relative to L) instead of drawn from [1e-4, 1e-2].
std::pair<ConvexPolyhedron, ConvexPolyhedron> make_contact(Rng& rng, Contact type, double& delta,
                                                           bool fixed_delta = false) {
  const ConvexPolyhedron a0 = random_shape(rng, static_cast<int>(rng.below(3)));
  const ConvexPolyhedron b0 = random_shape(rng, static_cast<int>(rng.below(3)));
  const Vec3 xa(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-1, 1));
  const ConvexPolyhedron a = a0.transformed(Pose{xa, testing::random_rotation(rng)});
  const double L = a.diameter();
  delta = (fixed_delta ? delta : std::pow(10.0, rng.uniform(-4.0, -2.0))) * L;
  if (type == Contact::kDeep) {
    Vec3 dir(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const auto b = b0.transformed(Pose{a.vertex_mean() + rng.uniform(0.0, 0.3) * L * dir.normalized(),
                                       testing::random_rotation(rng)});
    return {a, b};
  }
  const int fa = static_cast<int>(rng.below(a.num_faces()));
  const Feature A = type == Contact::kEdgeEdge
                        ? edge_feature(a, fa, static_cast<int>(rng.below(a.face_size(fa))))
                        : face_feature(a, fa);
  const int fb = static_cast<int>(rng.below(b0.num_faces()));
  Feature B;
  switch (type) {
    case Contact::kFaceFace: B = face_feature(b0, fb); break;
    case Contact::kEdgeFace:
    case Contact::kEdgeEdge: B = edge_feature(b0, fb, static_cast<int>(rng.below(b0.face_size(fb)))); break;
    default: B = vertex_feature(b0, b0.face_vertex(fb, 0)); break;
  }
  // Rotation taking B.direction to −A.direction, then a spin about A.direction (edges cross at an angle).
  const double spin = type == Contact::kEdgeEdge ? rng.uniform(0.3, 1.2) : rng.uniform(0.0, 2 * M_PI);
  const Quat q = Quat(Eigen::AngleAxisd(spin, A.direction)) * Quat::FromTwoVectors(B.direction, -A.direction);
  // Face–face: shift laterally by a little so that the face polygons overlap partly, generically.
  Vec3 lateral = Vec3::Zero();
  if (type == Contact::kFaceFace) {
    Vec3 t = A.direction.unitOrthogonal();
    lateral = rng.uniform(0.0, 0.05) * L * (Quat(Eigen::AngleAxisd(rng.uniform(0, 2 * M_PI), A.direction)) * t);
  }
  const Vec3 target = A.point - delta * A.direction + lateral;
  const ConvexPolyhedron b = b0.transformed(Pose{target - q * B.point, q});
  return {a, b};
}

const char* contact_name(Contact c) {
  switch (c) {
    case Contact::kFaceFace: return "face-face";
    case Contact::kEdgeFace: return "edge-face";
    case Contact::kVertexFace: return "vertex-face";
    case Contact::kEdgeEdge: return "edge-edge";
    default: return "deep";
  }
}

// Central differences of V under translation of a (step h).
Vec3 fd_translation(const ConvexPolyhedron& a, const ConvexPolyhedron& b, double h) {
  Vec3 g;
  for (int i = 0; i < 3; ++i) {
    const Vec3 e = h * Vec3::Unit(i);
    g[i] = (vol_of(testing::translated(a, e), b) - vol_of(testing::translated(a, -e), b)) / (2 * h);
  }
  return g;
}

}  // namespace

TEST_CASE("axis-aligned boxes: closed-form V, centroid and area vector", "[geometry][overlap]") {
  Rng rng(1);
  for (int k = 0; k < 200; ++k) {
    const Vec3 ha(rng.uniform(0.1, 1), rng.uniform(0.1, 1), rng.uniform(0.1, 1));
    const Vec3 hb(rng.uniform(0.1, 1), rng.uniform(0.1, 1), rng.uniform(0.1, 1));
    const Vec3 xa(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    const Vec3 xb = xa + Vec3(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
    const auto A = testing::translated(ConvexPolyhedron::box(ha), xa);
    const auto B = testing::translated(ConvexPolyhedron::box(hb), xb);
    Vec3 lo, hi, S;
    bool hit = true;
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::max(xa[i] - ha[i], xb[i] - hb[i]);
      hi[i] = std::min(xa[i] + ha[i], xb[i] + hb[i]);
      hit &= hi[i] > lo[i];
    }
    Overlap o;
    const bool got = overlap(A, B, o);
    require_finite(o);
    REQUIRE(got == hit);
    if (!hit) {
      REQUIRE(o.volume == 0.0);
      continue;
    }
    const Vec3 e = hi - lo;
    const double V = e.prod();
    for (int i = 0; i < 3; ++i) {
      // A face of I lies on ∂A where A's bound is the binding one: +x face if A's upper bound is the smaller.
      const double area = V / e[i];
      S[i] = ((xa[i] + ha[i] < xb[i] + hb[i]) ? area : 0.0) - ((xa[i] - ha[i] > xb[i] - hb[i]) ? area : 0.0);
    }
    REQUIRE(std::abs(o.volume - V) <= 1e-9 * std::min(8 * ha.prod(), 8 * hb.prod()));
    REQUIRE((o.centroid - 0.5 * (lo + hi)).norm() <= 1e-9 * 2);
    REQUIRE((o.area_vector - S).norm() <= kAccumulated * 10);
    require_symmetric(A, B, o, 2.0);
  }
}

TEST_CASE("random rotated pairs of every contact type match the exact CGAL oracle", "[geometry][overlap]") {
  Rng rng(31);
  for (Contact type : {Contact::kFaceFace, Contact::kEdgeFace, Contact::kVertexFace, Contact::kEdgeEdge,
                       Contact::kDeep}) {
    int tested = 0;
    double worst_v = 0.0, worst_c = 0.0;
    for (int k = 0; k < 200 && tested < 24; ++k) {
      double delta;
      const auto [a, b] = make_contact(rng, type, delta);
      Overlap o;
      overlap(a, b, o);
      require_finite(o);
      if (!(o.volume > 0.0)) continue;  // the constructed features may miss (e.g. face-face offset too large)
      const double L = std::max(a.diameter(), b.diameter());
      const double Vp = std::min(volume(a), volume(b));
      const ExactResult ex = exact_overlap(a, b, o.centroid);
      INFO(contact_name(type) << " pair " << k << " delta/L " << delta / L << " V/Vp " << o.volume / Vp);
      REQUIRE(ex.ok);  // our centroid must lie strictly inside every plane
      REQUIRE(std::abs(o.volume - ex.volume) <= 1e-9 * Vp);
      REQUIRE((o.centroid - ex.centroid).norm() <= 1e-9 * L);
      worst_v = std::max(worst_v, std::abs(o.volume - ex.volume) / Vp);
      worst_c = std::max(worst_c, (o.centroid - ex.centroid).norm() / L);
      require_symmetric(a, b, o, L);
      ++tested;
    }
    INFO(contact_name(type) << ": worst |dV|/Vp " << worst_v << ", |dc|/L " << worst_c);
    REQUIRE(tested >= 20);
  }
}

TEST_CASE("S and the rotational moments are the derivatives of V", "[geometry][overlap]") {
  Rng rng(47);
  for (Contact type : {Contact::kFaceFace, Contact::kEdgeFace, Contact::kVertexFace, Contact::kEdgeEdge,
                       Contact::kDeep}) {
    int tested = 0;
    for (int k = 0; k < 200 && tested < 12; ++k) {
      double delta;
      const auto [a, b] = make_contact(rng, type, delta);
      Overlap o;
      overlap(a, b, o);
      if (!(o.volume > 0.0)) continue;
      const double L = std::max(a.diameter(), b.diameter());
      const double S = o.area_vector.norm();
      const double depth = o.volume / S;
      if (depth < 1e-5 * L) continue;  // keep the round-off bound of the header (δ ≥ 1e-4 L up to shape factors)
      INFO(contact_name(type) << " pair " << k << " depth/L " << depth / L);
      const double hx = 1e-4 * std::min(depth, 1e-2 * L);  // see header
      const Vec3 g = fd_translation(a, b, hx);
      REQUIRE((g - o.area_vector).norm() <= 1e-6 * S);
      // Rotations of A about p_A and of B about p_B.
      const Vec3 pa = a.vertex_mean(), pb = b.vertex_mean();
      const Vec3 ta = o.moment_a + (o.centroid - pa).cross(o.area_vector);
      const Vec3 tb = o.moment_b - (o.centroid - pb).cross(o.area_vector);
      const double h = hx / L;
      for (int i = 0; i < 3; ++i) {
        const Vec3 ax = Vec3::Unit(i);
        const double fa = (vol_of(testing::rotated_about(a, pa, ax, h), b) -
                           vol_of(testing::rotated_about(a, pa, ax, -h), b)) / (2 * h);
        const double fb = (vol_of(a, testing::rotated_about(b, pb, ax, h)) -
                           vol_of(a, testing::rotated_about(b, pb, ax, -h))) / (2 * h);
        REQUIRE(std::abs(fa - ta[i]) <= 1e-6 * S * L);
        REQUIRE(std::abs(fb - tb[i]) <= 1e-6 * S * L);
      }
      ++tested;
    }
    REQUIRE(tested >= 10);
  }
}

TEST_CASE("coplanar tops and bottoms of neighbouring floe elements", "[geometry][overlap]") {
  Rng rng(5);
  for (int k = 0; k < 40; ++k) {
    ConvexPolyhedron a, b;
    if (k % 2 == 0) {  // Voronoi-like prisms sharing a vertical face
      const auto poly = testing::floe_polygon(rng, 1.0, 0.1);
      a = ConvexPolyhedron::prism(poly, -0.93, 0.07);
      b = ConvexPolyhedron::prism(testing::mirror_polygon(poly), -0.93, 0.07);
      b.translate(Vec3(-std::pow(10.0, rng.uniform(-4, -2)), 0, 0));
    } else {  // frusta side by side: slanted faces cross, top area of I != bottom area
      a = testing::hex_frustum(1.0, 0.8, -0.5, 0.5);
      b = testing::hex_frustum(1.0, 0.8, -0.5, 0.5);
      const Vec3 dir(std::cos(M_PI / 6), std::sin(M_PI / 6), 0);
      b.translate(rng.uniform(1.2, 1.35) * dir);  // d < 2·0.8·cos30 = 1.386: tops overlap too
    }
    // A common rigid motion keeps the tops coplanar up to round-off.
    const Pose P{Vec3(rng.uniform(-20, 20), rng.uniform(-20, 20), 0), k % 4 < 2 ? Quat::Identity()
                                                                               : testing::random_rotation(rng)};
    a = a.transformed(P);
    b = b.transformed(P);
    Overlap o;
    REQUIRE(overlap(a, b, o));
    require_finite(o);
    const double L = a.diameter(), S = o.area_vector.norm();
    require_symmetric(a, b, o, L);
    const Vec3 g = fd_translation(a, b, 1e-8 * L);  // see header: O(h/L) from the kink, h = 1e-8 L
    INFO("pair " << k << " S " << o.area_vector.transpose() << " fd " << g.transpose());
    REQUIRE((g - o.area_vector).norm() <= 1e-6 * S);
    // The coherent path (a stored first cut) must find the coplanar faces too.
    for (int f = 0; f < b.num_faces(); ++f) {
      OverlapHint h;
      h.first_cut = static_cast<std::int8_t>(f);
      Overlap o2;
      REQUIRE(overlap(a, b, o2, &h));
      REQUIRE((o2.area_vector - o.area_vector).norm() <= kAccumulated * L * L);
      REQUIRE(std::abs(o2.volume - o.volume) <= kAccumulated * L * L * L);
    }
  }
}

TEST_CASE("touching, identical, contained, tiny overlaps and the hint", "[geometry][overlap]") {
  Rng rng(9);
  const auto box = ConvexPolyhedron::box(Vec3(0.5, 0.3, 0.2));
  const double Vbox = 8 * 0.5 * 0.3 * 0.2;
  Overlap o;
  SECTION("touching faces, edges and vertices give V = 0") {
    for (int k = 0; k < 50; ++k) {
      const Pose P{Vec3(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-1, 1)),
                   k % 2 ? testing::random_rotation(rng) : Quat::Identity()};
      const Vec3 offs[3] = {Vec3(1.0, rng.uniform(-0.5, 0.5), rng.uniform(-0.3, 0.3)),  // face on face
                            Vec3(1.0, 0.6, rng.uniform(-0.3, 0.3)),                        // edge on edge
                            Vec3(1.0, 0.6, 0.4)};                                          // vertex on vertex
      for (const Vec3& d : offs) {
        const auto a = box.transformed(P);
        const auto b = testing::translated(box, d).transformed(P);
        REQUIRE_FALSE(overlap(a, b, o));
        require_finite(o);
        REQUIRE(o.volume <= kAccumulated * Vbox);
      }
      // Floe neighbours exactly sharing their face.
      const auto poly = testing::floe_polygon(rng, 1.0, 0.1);
      const auto pa = ConvexPolyhedron::prism(poly, -0.93, 0.07).transformed(P);
      const auto pb = ConvexPolyhedron::prism(testing::mirror_polygon(poly), -0.93, 0.07).transformed(P);
      overlap(pa, pb, o);
      require_finite(o);
      REQUIRE(o.volume <= kAccumulated);
    }
  }
  SECTION("vertex touching a face and edge touching an edge (rotated box on a box)") {
    const Quat q = Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitY())) * Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()));
    auto b = box.transformed(Pose{Vec3::Zero(), q});
    double lo = 1e300;
    for (int i = 0; i < b.num_vertices(); ++i) lo = std::min(lo, b.vertex(i).z());
    b.translate(Vec3(0.1, 0.05, 0.2 - lo));  // lowest vertex exactly on the top face z = 0.2
    overlap(box, b, o);
    require_finite(o);
    REQUIRE(o.volume <= kAccumulated * Vbox);
    auto e = box.transformed(Pose{Vec3::Zero(), Quat(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitY()))});
    lo = 1e300;
    for (int i = 0; i < e.num_vertices(); ++i) lo = std::min(lo, e.vertex(i).z());
    e.translate(Vec3(0.05, 0.1, 0.2 - lo));
    overlap(box, e, o);  // lowest edge of e on the top face: edge-on-face touching
    require_finite(o);
    REQUIRE(o.volume <= kAccumulated * Vbox);
  }
  SECTION("identical bodies: V = vol, centroid, S = 0") {
    for (int k = 0; k < 20; ++k) {
      const auto p = testing::random_rubble(rng, 12, Vec3(0.5, 0.35, 0.25))
                         .transformed(Pose{Vec3(rng.uniform(-9, 9), 0, 0), testing::random_rotation(rng)});
      const auto mp = mass_properties(p);
      REQUIRE(overlap(p, p, o));
      require_finite(o);
      REQUIRE(std::abs(o.volume - mp.volume) <= kAccumulated * 10 * mp.volume);
      REQUIRE((o.centroid - mp.centroid).norm() <= kAccumulated * 10);
      REQUIRE(o.area_vector.norm() <= kAccumulated * 10);
      REQUIRE(o.moment_a.norm() <= kAccumulated * 10);
    }
  }
  SECTION("containment: V = vol of the inner body, S = 0 when strictly inside") {
    for (int k = 0; k < 20; ++k) {
      const Pose P{Vec3(rng.uniform(-9, 9), 0, 0), testing::random_rotation(rng)};
      const auto outer = ConvexPolyhedron::box(Vec3(1, 1, 1)).transformed(P);
      const auto inner = testing::random_rubble(rng, 12, Vec3(0.5, 0.35, 0.25)).transformed(
          Pose{P.x + Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)),
               testing::random_rotation(rng)});
      const auto mp = mass_properties(inner);
      for (int order = 0; order < 2; ++order) {
        REQUIRE(overlap(order ? inner : outer, order ? outer : inner, o));
        require_finite(o);
        REQUIRE(std::abs(o.volume - mp.volume) <= kAccumulated * 10 * mp.volume);
        REQUIRE((o.centroid - mp.centroid).norm() <= kAccumulated * 10);
        REQUIRE(o.area_vector.norm() <= kAccumulated * 10);
      }
    }
  }
  SECTION("overlaps of 1e-12 of the particle volume") {
    int tiny_hits = 0;
    for (int k = 0; k < 50; ++k) {
      const Vec3 h(0.5, 0.3, 0.2);
      const double L = 1.0;
      const auto a = ConvexPolyhedron::box(h);
      const double want = 1e-12 * Vbox;  // V = depth × (2h_y)(2h_z) for a face-to-face overlap
      auto b = testing::translated(a, Vec3(2 * h.x() - want / (4 * h.y() * h.z()), rng.uniform(-0.1, 0.1), 0));
      // The closed form from the coordinates as stored (a difference of nearby doubles is exact).
      double bx = 1e300;
      for (int i = 0; i < b.num_vertices(); ++i) bx = std::min(bx, b.vertex(i).x());
      const double depth = h.x() - bx;
      const double ylo = std::max(-h.y(), b.vertex(0).y()), yhi = std::min(h.y(), b.vertex(2).y());
      const double closed = depth * (yhi - ylo) * 2 * h.z();
      overlap(a, b, o);
      require_finite(o);
      REQUIRE(std::abs(o.volume - closed) <= 1e-3 * closed);
      require_symmetric(a, b, o, L);
      // Rotated rubble, vertex into face by 1e-4 L: V ~ 1e-12 of the particle volume; against the exact oracle
      // (relative error ~ε L/δ ~ 1e-12; tolerance 1e-6 relative).
      double delta = 1e-4;
      auto [ra, rb] = make_contact(rng, Contact::kVertexFace, delta, true);
      overlap(ra, rb, o);
      require_finite(o);
      if (o.volume > 0.0) {
        REQUIRE(o.volume < 1e-9 * volume(ra));
        const ExactResult ex = exact_overlap(ra, rb, o.centroid);
        REQUIRE(ex.ok);
        REQUIRE(std::abs(o.volume - ex.volume) <= 1e-6 * ex.volume);
        ++tiny_hits;
      }
    }
    REQUIRE(tiny_hits >= 25);
  }
  SECTION("separating-plane hint: stored, reused, and never hides a contact") {
    const auto a = testing::random_rubble(rng, 12, Vec3(0.5, 0.35, 0.25));
    ConvexPolyhedron b;
    OverlapHint hint;
    for (int k = 0; k < 100 && hint.separating_face < 0; ++k) {  // a separated pair whose AABBs overlap
      b = testing::random_rubble(rng, 12, Vec3(0.5, 0.35, 0.25))
              .transformed(Pose{Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), 0.6),
                                testing::random_rotation(rng)});
      hint = OverlapHint{};
      if (overlap(a, b, o, &hint)) hint.separating_face = -1;
    }
    REQUIRE(hint.separating_face >= 0);
    REQUIRE_FALSE(overlap(a, b, o, &hint));
    REQUIRE(hint.separating_face >= 0);
    for (int k = 0; k < 100; ++k) {  // approach step by step with the hint kept: same answer as without
      b.translate(Vec3(0, 0, -0.01));
      Overlap o2;
      const bool with = overlap(a, b, o, &hint);
      const bool without = overlap(a, b, o2);
      REQUIRE(with == without);
      // The hint reorders the clipping planes (its first cut goes first), so the bits may differ by round-off.
      REQUIRE(std::abs(o.volume - o2.volume) <= kAccumulated * 1.0);
      REQUIRE((o.area_vector - o2.area_vector).norm() <= kAccumulated * 1.0);
    }
    REQUIRE(o.volume > 0.0);
    REQUIRE(hint.first_cut >= 0);  // the coherent path was taken in the last steps
  }
  SECTION("a stored first cut, right, stale or wrong, gives the answer without the hint") {
    // Every face of B as the first cut: planes that cut deepest, cut little, or do not cut A at all (the
    // fallback to the full table). Compared to round-off (kAccumulated relative to L³, L², L³: the clipping
    // orders differ); a wrong plane set or a lost coplanar face errs by a whole face's share.
    int compared = 0;
    for (int k = 0; k < 40; ++k) {
      double delta;
      const auto [a, b] = make_contact(rng, static_cast<Contact>(k % 5), delta);
      Overlap ref;
      if (!overlap(a, b, ref)) continue;
      const double L = std::max(a.diameter(), b.diameter());
      for (int g = 0; g < b.num_faces(); ++g) {
        OverlapHint h;
        h.first_cut = static_cast<std::int8_t>(g);
        Overlap o2;
        REQUIRE(overlap(a, b, o2, &h));
        REQUIRE(std::abs(o2.volume - ref.volume) <= kAccumulated * L * L * L);
        REQUIRE((o2.centroid - ref.centroid).norm() <= kAccumulated * L);
        REQUIRE((o2.area_vector - ref.area_vector).norm() <= kAccumulated * L * L);
        REQUIRE((o2.moment_a - ref.moment_a).norm() <= kAccumulated * L * L * L);
        REQUIRE((o2.moment_b - ref.moment_b).norm() <= kAccumulated * L * L * L);
        ++compared;
      }
    }
    REQUIRE(compared >= 200);
  }
}
