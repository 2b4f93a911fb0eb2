// Rung `geometry` — splitting a convex polyhedron by a plane (geometry::clip_by_plane; buoyancy and drag).
//
// Claims and references:
//  1. Box [−a,a]×[−b,b]×[−c,c] cut by z = t (closed form): V_below = 4ab(t+c), centroid z = (t−c)/2, V_above
//     = 4ab(c−t), cut polygon = the 2a×2b rectangle at height t (area 4ab, centroid (0,0,t)); wetted area of the
//     side faces x = ±a: 2b(t+c), y = ±b: 2a(t+c), bottom 4ab, top 0.
//  2. Conservation (divergence theorem; the parts tile the body): V_below + V_above = V and
//     V_b c_b + V_a c_a = V c for random rotated rubble (convex hulls of 12 points), prisms and random planes.
//  3. The below part is closed: Σ_f A_f,below n_f + A_cut n = 0 (vector area of a closed surface vanishes),
//     which ties every per-face wetted area to the cut area.
//  4. Cut polygon = derivative of the submerged part with respect to the plane offset (Cavalieri):
//     dV_below/dd = A_cut and d(V_below c_below)/dd = A_cut c_cut; checked by central differences.
//  5. Degenerate planes: through a face (top at the water line: fully below, cut = that face), through the
//     bottom face (nothing below, cut = bottom face), through an edge or vertices only (cut area 0 or the exact
//     diagonal section), missing the body: exact splits, finite, never NaN.
// Tolerances: 1 and 5 are exact up to round-off: kAccumulated (1e-12) relative to the scale of the quantity
// (the fans sum O(50) products). 2 and 3 are identities of the same floating-point sums: kAccumulated × the
// body's scale (V, V·L, L²), ×10 for bodies posed 50 m from the origin (coordinates of magnitude 50 L carry
// 50× the round-off). 4: V_below(d) is a cubic polynomial in d between vertex heights, so the central difference
// with step h has error h²·V'''/6; with h = 1e-5 L and V''' ~ A/L the relative error is ~1e-10, and round-off
// is ε·V/h ~ 1e-11 A; tolerance 1e-7 relative leaves three orders of margin yet catches any O(1) error.
#include <catch2/catch.hpp>
#include <cmath>

#include "common/tolerance.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/plane_clip.hpp"
#include "random_polyhedra.hpp"

using namespace ridgedem;
using namespace ridgedem::geometry;
using verify::kAccumulated;

namespace {

void require_finite(const PlaneClip& c, int nf) {
  REQUIRE(std::isfinite(c.volume_below));
  REQUIRE(std::isfinite(c.volume_above));
  REQUIRE(c.centroid_below.allFinite());
  REQUIRE(c.centroid_above.allFinite());
  REQUIRE(std::isfinite(c.cut_area));
  REQUIRE(c.cut_centroid.allFinite());
  for (int f = 0; f < nf; ++f) {
    REQUIRE(std::isfinite(c.face_area_below[f]));
    REQUIRE(c.face_centroid_below[f].allFinite());
  }
}

// Σ_f A_f,below n_f + A_cut n: zero for a closed below part.
Vec3 below_closure(const ConvexPolyhedron& p, const Vec3& n, const PlaneClip& c) {
  Vec3 s = c.cut_area * n;
  for (int f = 0; f < p.num_faces(); ++f) s += c.face_area_below[f] * p.normal(f);
  return s;
}

}  // namespace

TEST_CASE("box cut by an axis plane matches the closed form", "[geometry][clip]") {
  const double a = 1.0, b = 0.5, c = 0.25;
  const auto box = ConvexPolyhedron::box(Vec3(a, b, c));
  for (double t : {-0.2, -0.05, 0.0, 0.1, 0.24}) {
    PlaneClip pc;
    clip_by_plane(box, Vec3::UnitZ(), t, pc);
    require_finite(pc, box.num_faces());
    const double Vb = 4 * a * b * (t + c), Va = 4 * a * b * (c - t);
    REQUIRE(std::abs(pc.volume_below - Vb) <= kAccumulated * 8 * a * b * c);
    REQUIRE(std::abs(pc.volume_above - Va) <= kAccumulated * 8 * a * b * c);
    REQUIRE((pc.centroid_below - Vec3(0, 0, (t - c) / 2)).norm() <= kAccumulated * a);
    REQUIRE((pc.centroid_above - Vec3(0, 0, (t + c) / 2)).norm() <= kAccumulated * a);
    REQUIRE(std::abs(pc.cut_area - 4 * a * b) <= kAccumulated * 4 * a * b);
    REQUIRE((pc.cut_centroid - Vec3(0, 0, t)).norm() <= kAccumulated * a);
    // Faces of ConvexPolyhedron::box: 0 bottom (−z), 1 top (+z), 2 y = −b, 3 y = +b, 4 x = +a, 5 x = −a.
    const double expect[6] = {4 * a * b, 0.0, 2 * a * (t + c), 2 * a * (t + c), 2 * b * (t + c), 2 * b * (t + c)};
    for (int f = 0; f < 6; ++f) REQUIRE(std::abs(pc.face_area_below[f] - expect[f]) <= kAccumulated * 4 * a * b);
    REQUIRE((pc.face_centroid_below[4] - Vec3(a, 0, (t - c) / 2)).norm() <= kAccumulated * a);
  }
}

TEST_CASE("clip conserves volume and first moment for random bodies and planes", "[geometry][clip]") {
  Rng rng(2024);
  for (int k = 0; k < 300; ++k) {
    ConvexPolyhedron body;
    if (k % 3 == 0) {
      body = ConvexPolyhedron::prism(testing::floe_polygon(rng, 1.0, 0.1), -0.93, 0.07);
    } else {
      body = testing::random_rubble(rng, 12, Vec3(1.0, 0.7, 0.4));
    }
    const bool far = k % 2 == 1;  // posed 50 m away: coordinates carry 50× the round-off
    const Pose pose{far ? Vec3(rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-1, 1)) : Vec3::Zero(),
                    testing::random_rotation(rng)};
    const auto p = body.transformed(pose);
    const auto mp = mass_properties(p);
    const double L = p.diameter(), V = mp.volume, scale = far ? 50.0 : 1.0;
    Vec3 n(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    n.normalize();
    const double d = n.dot(mp.centroid) + rng.uniform(-0.6, 0.6) * L;  // some planes miss the body
    PlaneClip pc;
    clip_by_plane(p, n, d, pc);
    require_finite(pc, p.num_faces());
    REQUIRE(pc.volume_below >= 0.0);
    REQUIRE(pc.volume_above >= 0.0);
    REQUIRE(std::abs(pc.volume_below + pc.volume_above - V) <= kAccumulated * scale * V);
    const Vec3 m = pc.volume_below * pc.centroid_below + pc.volume_above * pc.centroid_above;
    REQUIRE((m - V * mp.centroid).norm() <= kAccumulated * scale * scale * V * L);
    REQUIRE(below_closure(p, n, pc).norm() <= kAccumulated * scale * L * L);
    // Cut centroid lies in the plane.
    if (pc.cut_area > 0.0) REQUIRE(std::abs(n.dot(pc.cut_centroid) - d) <= kAccumulated * scale * L);
  }
}

TEST_CASE("cut polygon is the offset derivative of the submerged part", "[geometry][clip]") {
  Rng rng(77);
  for (int k = 0; k < 100; ++k) {
    const auto p = testing::random_rubble(rng, 12, Vec3(1.0, 0.7, 0.4)).transformed(
        Pose{Vec3(rng.uniform(-1, 1), 0, 0), testing::random_rotation(rng)});
    const double L = p.diameter();
    Vec3 n(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    n.normalize();
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < p.num_vertices(); ++i) {
      lo = std::min(lo, n.dot(p.vertex(i)));
      hi = std::max(hi, n.dot(p.vertex(i)));
    }
    const double d = lo + rng.uniform(0.05, 0.95) * (hi - lo);  // a plane that cuts the body
    const double h = 1e-5 * L;  // see header: truncation h²V'''/6 ~ 1e-10 A, round-off ε V/h ~ 1e-11 A
    PlaneClip c0, cp, cm;
    clip_by_plane(p, n, d, c0);
    clip_by_plane(p, n, d + h, cp);
    clip_by_plane(p, n, d - h, cm);
    REQUIRE(c0.cut_area > 0.0);
    const double dV = (cp.volume_below - cm.volume_below) / (2 * h);
    REQUIRE(std::abs(dV - c0.cut_area) <= 1e-7 * c0.cut_area);
    const Vec3 dM = (cp.volume_below * cp.centroid_below - cm.volume_below * cm.centroid_below) / (2 * h);
    REQUIRE((dM - c0.cut_area * c0.cut_centroid).norm() <= 1e-7 * c0.cut_area * (L + c0.cut_centroid.norm()));
  }
}

TEST_CASE("degenerate planes: through faces, edges, vertices, or missing the body", "[geometry][clip]") {
  const double a = 1.0, b = 0.5, c = 0.25;
  const auto box = ConvexPolyhedron::box(Vec3(a, b, c));
  const double V = 8 * a * b * c;
  PlaneClip pc;
  SECTION("top face in the plane: fully below, section = top face") {
    clip_by_plane(box, Vec3::UnitZ(), c, pc);
    require_finite(pc, 6);
    REQUIRE(std::abs(pc.volume_below - V) <= kAccumulated * V);
    REQUIRE(pc.volume_above <= kAccumulated * V);
    REQUIRE(std::abs(pc.cut_area - 4 * a * b) <= kAccumulated * 4 * a * b);
    REQUIRE((pc.cut_centroid - Vec3(0, 0, c)).norm() <= kAccumulated);
    REQUIRE(std::abs(pc.face_area_below[1] - 4 * a * b) <= kAccumulated * 4 * a * b);  // in both half-spaces
  }
  SECTION("bottom face in the plane: nothing below, section = bottom face") {
    clip_by_plane(box, Vec3::UnitZ(), -c, pc);
    require_finite(pc, 6);
    REQUIRE(pc.volume_below <= kAccumulated * V);
    REQUIRE(std::abs(pc.volume_above - V) <= kAccumulated * V);
    REQUIRE(std::abs(pc.cut_area - 4 * a * b) <= kAccumulated * 4 * a * b);
    for (int f = 2; f < 6; ++f) REQUIRE(pc.face_area_below[f] <= kAccumulated);
  }
  SECTION("plane through an edge only: no section area") {
    const Vec3 n = Vec3(1, 0, 1).normalized();
    clip_by_plane(box, n, n.dot(Vec3(a, 0, c)), pc);
    require_finite(pc, 6);
    REQUIRE(std::abs(pc.volume_below - V) <= kAccumulated * V);
    REQUIRE(pc.cut_area <= kAccumulated);
  }
  SECTION("plane through a vertex only") {
    const Vec3 n = Vec3(a, b, c).normalized();
    clip_by_plane(box, n, n.dot(Vec3(a, b, c)), pc);
    require_finite(pc, 6);
    REQUIRE(std::abs(pc.volume_below - V) <= kAccumulated * V);
    REQUIRE(pc.cut_area <= kAccumulated);
  }
  SECTION("diagonal plane through four vertices: two equal wedges, rectangular section") {
    const Vec3 n = Vec3(c, 0, -a).normalized();  // contains the edges (−a,·,−c) and (a,·,c)
    clip_by_plane(box, n, 0.0, pc);
    require_finite(pc, 6);
    REQUIRE(std::abs(pc.volume_below - V / 2) <= kAccumulated * V);
    REQUIRE(std::abs(pc.volume_above - V / 2) <= kAccumulated * V);
    REQUIRE(std::abs(pc.cut_area - 2 * b * 2 * std::hypot(a, c)) <= kAccumulated * V);
    REQUIRE(pc.cut_centroid.norm() <= kAccumulated);
    REQUIRE(below_closure(box, n, pc).norm() <= kAccumulated);
  }
  SECTION("plane missing the body") {
    clip_by_plane(box, Vec3::UnitZ(), 10.0, pc);
    require_finite(pc, 6);
    REQUIRE(std::abs(pc.volume_below - V) <= kAccumulated * V);
    REQUIRE(pc.volume_above == 0.0);
    REQUIRE(pc.cut_area == 0.0);
    clip_by_plane(box, Vec3::UnitZ(), -10.0, pc);
    require_finite(pc, 6);
    REQUIRE(pc.volume_below == 0.0);
    REQUIRE(std::abs(pc.volume_above - V) <= kAccumulated * V);
    for (int f = 0; f < 6; ++f) REQUIRE(pc.face_area_below[f] == 0.0);
  }
  SECTION("floating prism: draft and wetted area of a floe at rest") {
    Rng rng(5);
    const auto poly = testing::floe_polygon(rng, 1.0, 0.1);
    const auto pr = ConvexPolyhedron::prism(poly, -0.93, 0.07);
    clip_by_plane(pr, Vec3::UnitZ(), 0.0, pc);
    const double A = volume(pr) / 1.0;  // prism height 1 m: volume = polygon area
    REQUIRE(std::abs(pc.volume_below - 0.93 * A) <= kAccumulated * A);
    REQUIRE(std::abs(pc.cut_area - A) <= kAccumulated * A);
    REQUIRE(std::abs(pc.face_area_below[0] - A) <= kAccumulated * A);  // bottom fully wetted
    REQUIRE(pc.face_area_below[1] == 0.0);                              // top dry
  }
}
