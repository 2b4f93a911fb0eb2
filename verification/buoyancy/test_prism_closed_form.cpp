// Rung `buoyancy` — the closed-form submerged part of a right prism (hydro/prism_part_below, MODEL.md §5) equals
// the face-clipping path, and the switch between them happens where an end-face vertex crosses the plane.
//
// Claims and references:
//  1. Recognition (geometry::right_prism, from the body-frame vertices only): the Voronoi prisms of a floe
//     tessellation, a box and a prism posed at a random orientation are right prisms with the right length and
//     base area; a sheared (oblique) prism and a frustum (top scaled) are not, with a defect of 1e-6 of the
//     body size (10^4 x the 1e-10 tolerance), nor is an irregular octahedron.
//  2. Over random poses of 16 floe prisms (small tilts about the floating draft and arbitrary rotations, heaves
//     across the whole body), whenever the closed form applies it agrees with hydro::part_below_clipped (the
//     divergence-theorem clip, an independent computation) in volume and section area to 1e-12 relative and in
//     centroid to 1e-12 of the body diameter (both are exact up to round-off over O(50) operations on
//     coordinates of body size: kAccumulated); and hydro::Buoyancy's force and torque equal ρ_w g V e_z and
//     R c × F from the clip to 1e-12 relative (torque relative to |F| × diameter, lever arms can vanish).
//     Whether the closed form applies is checked against the vertex predicate "every vertex of the lower end
//     has n·r − d <= 0 and every vertex of the upper end has n·r − d >= 0" evaluated on the posed vertices.
//  3. The switch: tilting a floating prism about a horizontal axis, the closed form applies up to the tilt θ*
//     where the first top vertex reaches the plane (found by bisection on that vertex alone) and not beyond:
//     at θ*(1 − 1e-7) it applies, at θ*(1 + 1e-7) part_below takes the clip; V and the centroid are continuous
//     there (the jump is below 1e-6 relative: dV/dθ × 2e-7 θ* plus round-off). Likewise heaving a tilted prism
//     down until the first bottom vertex rises through the plane.
#include <catch2/catch.hpp>
#include <cmath>

#include "common/tolerance.hpp"
#include "core/rng.hpp"
#include "geometry/floe_tessellation.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/right_prism.hpp"
#include "hydro/buoyancy.hpp"
#include "hydro/prism_part_below.hpp"

using namespace ridgedem;
using namespace ridgedem::geometry;

namespace {

constexpr double kTol = verify::kAccumulated;  // exact formulas on both sides; O(50) operations of body size

std::vector<ConvexPolyhedron> floe_prisms(int count) {
  FloeTessellationParams p;
  p.length = 6.0;
  p.width = 3.0;
  p.z_bottom = -0.9 * 0.4;
  p.z_top = 0.1 * 0.4;
  p.mean_size = 0.5;
  p.seed = 14;
  const FloeTessellation t = tessellate_floe(p);
  std::vector<ConvexPolyhedron> out;
  for (std::size_t k = 0; k < t.cells.size() && static_cast<int>(out.size()) < count; k += 3)
    out.push_back(principal_form(t.cells[k].shape).body);
  return out;
}

Quat random_rotation(Rng& rng) {
  return Quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
}

/// The vertex predicate of claim 2 on the body-frame vertices (independent of the prism's base table).
bool ends_straddle(const ConvexPolyhedron& body, const RightPrism& P, const Vec3& n, double d) {
  const double sgn = n.dot(P.axis) >= 0 ? 1.0 : -1.0;
  const double tmid = P.axis.dot(P.centre);
  for (int i = 0; i < body.num_vertices(); ++i) {
    const Vec3& r = body.vertex(i);
    const bool lower = sgn * (P.axis.dot(r) - tmid) < 0;
    const double s = n.dot(r) - d;
    if (lower ? s > 0 : s < 0) return false;
  }
  return true;
}

/// The floe prism's body-frame vertical: its axis oriented so the floe's top is up; returns the rotation that
/// maps the body frame to a world frame with the axis along +z (the upright floating pose).
Quat upright(const RightPrism& P) { return Quat::FromTwoVectors(P.axis, Vec3::UnitZ()); }

/// n_b, d of the plane z = 0 in the body frame of a body posed at (x, q).
void body_plane(const Vec3& x, const Quat& q, Vec3& nb, double& d) {
  nb = q.toRotationMatrix().row(2).transpose();
  d = -x.z();
}

}  // namespace

TEST_CASE("right prisms are recognised from their vertices, near-prisms are not", "[buoyancy][prism]") {
  for (const auto& body : floe_prisms(16)) {
    const auto P = right_prism(body);
    REQUIRE(P.has_value());
    REQUIRE(std::abs(P->length - 0.4) <= kTol);
    REQUIRE(verify::rel_diff(P->area * P->length, volume(body)) <= kTol);
    REQUIRE(P->centre.norm() <= kTol * body.diameter());  // the principal frame's origin is the centroid
  }
  REQUIRE(right_prism(ConvexPolyhedron::box(Vec3(0.3, 0.7, 0.2))).has_value());

  const std::vector<Vec2> poly = {{0, 0}, {1.0, -0.1}, {1.3, 0.6}, {0.4, 1.1}, {-0.2, 0.5}};
  Rng rng(7);
  const auto posed = ConvexPolyhedron::prism(poly, -0.2, 0.3).transformed(Pose{Vec3(3, -1, 2), random_rotation(rng)});
  const auto Pp = right_prism(posed);
  REQUIRE(Pp.has_value());
  REQUIRE(std::abs(Pp->length - 0.5) <= kTol);

  // Near-prisms: defects of 1e-6 of the size.
  const double eps = 1e-6;
  std::vector<Vec3> v;
  for (const auto& p : poly) v.emplace_back(p.x(), p.y(), -0.2);
  for (const auto& p : poly) v.emplace_back(p.x(), p.y(), 0.3);
  const int m = static_cast<int>(poly.size());
  std::vector<std::vector<int>> f;
  std::vector<int> bottom, top;
  for (int i = m - 1; i >= 0; --i) bottom.push_back(i);
  for (int i = 0; i < m; ++i) top.push_back(m + i);
  f.push_back(bottom);
  f.push_back(top);
  for (int i = 0; i < m; ++i) f.push_back({i, (i + 1) % m, m + (i + 1) % m, m + i});
  REQUIRE(right_prism(ConvexPolyhedron::from_faces(v, f, "right")).has_value());
  {
    auto s = v;  // sheared: the top moved sideways (an oblique prism; lateral faces stay planar)
    for (int i = m; i < 2 * m; ++i) s[i].x() += eps;
    const auto sheared = ConvexPolyhedron::from_faces(s, f, "sheared");
    REQUIRE_FALSE(right_prism(sheared).has_value());
    // and buoyancy takes the clip for it: part_below is part_below_clipped bit for bit
    const hydro::ShapeFaces sf = hydro::shape_faces(sheared);
    REQUIRE_FALSE(sf.prism.has_value());
    const Vec3 n = Vec3(0.05, -0.03, 1.0).normalized();
    const auto a = hydro::part_below(sheared, sf, n, 0.1), b = hydro::part_below_clipped(sheared, sf, n, 0.1);
    REQUIRE(a.volume == b.volume);
    REQUIRE(a.centroid == b.centroid);
  }
  {
    auto s = v;  // sheared by a tilt of the axis that keeps the ends parallel
    for (int i = m; i < 2 * m; ++i) s[i] += Vec3(0.3 * eps, 0.8 * eps, 0);
    REQUIRE_FALSE(right_prism(ConvexPolyhedron::from_faces(s, f, "oblique")).has_value());
  }
  {
    // A frustum: the top scaled about its centroid (which is above the base's, so the lateral faces stay planar).
    auto s = v;
    Vec3 c = Vec3::Zero();
    for (int i = m; i < 2 * m; ++i) c += s[i] / m;
    for (int i = m; i < 2 * m; ++i) s[i] = c + (1 + eps) * (s[i] - c);
    REQUIRE_FALSE(right_prism(ConvexPolyhedron::from_faces(s, f, "frustum")).has_value());
  }
  {
    const std::vector<Vec3> o = {{0.5, 0, 0}, {-0.4, 0, 0}, {0, 0.6, 0}, {0, -0.3, 0}, {0, 0, 0.7}, {0, 0, -0.5}};
    const std::vector<std::vector<int>> fo = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                              {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    REQUIRE_FALSE(right_prism(ConvexPolyhedron::from_faces(o, fo, "octahedron")).has_value());
  }
}

TEST_CASE("closed-form submerged part of floe prisms equals the clip over random poses", "[buoyancy][prism]") {
  const auto bodies = floe_prisms(16);
  std::vector<hydro::ShapeFaces> faces;
  for (const auto& b : bodies) faces.push_back(hydro::shape_faces(b));
  Rng rng(20261216);
  int closed = 0, clipped = 0;
  double worst_v = 0, worst_c = 0, worst_a = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const std::size_t k = trial % bodies.size();
    const auto& P = *faces[k].prism;
    const double diam = bodies[k].diameter();
    // Half the trials near the floating pose (tilts up to ~15 degrees), half arbitrary.
    Quat q;
    if (trial % 2 == 0) {
      const Vec3 axis = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), 0).normalized();
      q = Quat(Eigen::AngleAxisd(rng.uniform(0, 0.25), axis)) * upright(P);
    } else {
      q = random_rotation(rng);
    }
    const double heave = trial % 2 == 0 ? rng.uniform(-0.7, 0.7) * P.length : rng.uniform(-0.6, 0.6) * diam;
    const Vec3 x(rng.uniform(-50, 50), rng.uniform(-50, 50), heave);
    Vec3 n;
    double d;
    body_plane(x, q, n, d);
    hydro::BodyPartBelow cf;
    const bool applies = hydro::prism_part_below(P, n, d, cf);
    REQUIRE(applies == ends_straddle(bodies[k], P, n, d));
    const auto ref = hydro::part_below_clipped(bodies[k], faces[k], n, d);
    const auto used = hydro::part_below(bodies[k], faces[k], n, d);
    if (!applies) {
      ++clipped;
      REQUIRE(used.volume == ref.volume);  // the dispatcher fell back to the clip
      continue;
    }
    ++closed;
    REQUIRE(used.volume == cf.volume);
    worst_v = std::max(worst_v, verify::rel_diff(cf.volume, ref.volume));
    worst_c = std::max(worst_c, (cf.centroid - ref.centroid).norm() / diam);
    worst_a = std::max(worst_a, verify::rel_diff(cf.section_area, ref.section_area));
    REQUIRE(verify::rel_diff(cf.volume, ref.volume) <= kTol);
    REQUIRE((cf.centroid - ref.centroid).norm() <= kTol * diam);
    REQUIRE(verify::rel_diff(cf.section_area, ref.section_area) <= kTol);

    // Through hydro::Buoyancy: force and torque against the clip's.
    PosedShapes shapes;
    shapes.body.push_back(bodies[k]);
    ParticleState s;
    s.add(x, q, 1.0, Vec3::Ones(), 0, Motion::free);
    shapes.update(s);
    hydro::WaterParams w;
    w.enabled = true;
    hydro::Buoyancy b(&shapes, &s, w, 9.81);
    b.accumulate(ForceContext{}, s);
    const Vec3 F(0, 0, w.rho_w * 9.81 * ref.volume);
    const Vec3 T = (q.toRotationMatrix() * ref.centroid).cross(F);
    REQUIRE((s.force[0] - F).norm() <= kTol * F.norm());
    REQUIRE((s.torque[0] - T).norm() <= kTol * F.norm() * diam);
  }
  WARN("closed form " << closed << ", clip " << clipped << "; worst relative: volume " << worst_v
                      << ", centroid/diameter " << worst_c << ", section " << worst_a);
  REQUIRE(closed > 1000);
  REQUIRE(clipped > 1000);
}

TEST_CASE("the closed form hands over to the clip where an end vertex crosses the plane", "[buoyancy][prism]") {
  const auto bodies = floe_prisms(4);
  for (const auto& body : bodies) {
    const hydro::ShapeFaces sf = hydro::shape_faces(body);
    const RightPrism& P = *sf.prism;
    const Vec3 tilt_axis = P.e1;  // horizontal in the upright pose
    // Top crossing: floating at draft 0.9 L, tilted by θ; the highest-s-deficit top vertex is the first to dip.
    {
      const Vec3 x(1.0, 2.0, -0.4 * P.length);  // centroid 0.4 L below z = 0: draft 0.9 L
      auto min_top = [&](double th) {
        const Quat q = upright(P) * Quat(Eigen::AngleAxisd(th, tilt_axis));
        Vec3 n;
        double d;
        body_plane(x, q, n, d);
        double smin = 1e300;
        for (int i = 0; i < body.num_vertices(); ++i)
          if (P.axis.dot(body.vertex(i) - P.centre) > 0) smin = std::min(smin, n.dot(body.vertex(i)) - d);
        return smin;
      };
      double a = 0.0, c = 1.0;  // min_top(0) = 0.1 L > 0; at 1 rad a top vertex is below
      REQUIRE(min_top(a) > 0);
      REQUIRE(min_top(c) < 0);
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (a + c);
        (min_top(mid) > 0 ? a : c) = mid;
      }
      const double th = 0.5 * (a + c);
      hydro::BodyPartBelow r[2];
      bool applies[2];
      for (int side = 0; side < 2; ++side) {
        const Quat q = upright(P) * Quat(Eigen::AngleAxisd(th * (side ? 1 + 1e-7 : 1 - 1e-7), tilt_axis));
        Vec3 n;
        double d;
        body_plane(x, q, n, d);
        hydro::BodyPartBelow cf;
        applies[side] = hydro::prism_part_below(P, n, d, cf);
        r[side] = hydro::part_below(body, sf, n, d);
        if (applies[side]) {
          const auto ref = hydro::part_below_clipped(body, sf, n, d);
          REQUIRE(verify::rel_diff(cf.volume, ref.volume) <= kTol);
          REQUIRE((cf.centroid - ref.centroid).norm() <= kTol * body.diameter());
        }
      }
      REQUIRE(applies[0]);
      REQUIRE_FALSE(applies[1]);
      REQUIRE(verify::rel_diff(r[1].volume, r[0].volume) <= 1e-6);
      REQUIRE((r[1].centroid - r[0].centroid).norm() <= 1e-6 * body.diameter());
    }
    // Bottom crossing: tilted by 0.1 rad, heaved up (the plane moves down the body) until a bottom vertex is
    // above the plane.
    {
      const Quat q = upright(P) * Quat(Eigen::AngleAxisd(0.1, tilt_axis));
      const Vec3 nb = q.toRotationMatrix().row(2).transpose();
      double smax = -1e300;
      for (int i = 0; i < body.num_vertices(); ++i)
        if (P.axis.dot(body.vertex(i) - P.centre) < 0) smax = std::max(smax, nb.dot(body.vertex(i)));
      // The first bottom vertex leaves the water when d = smax (plane n·r = d through it).
      hydro::BodyPartBelow cf;
      REQUIRE(hydro::prism_part_below(P, nb, smax + 1e-9 * body.diameter(), cf));
      const auto in = hydro::part_below(body, sf, nb, smax + 1e-9 * body.diameter());
      REQUIRE_FALSE(hydro::prism_part_below(P, nb, smax - 1e-9 * body.diameter(), cf));
      const auto out = hydro::part_below(body, sf, nb, smax - 1e-9 * body.diameter());
      REQUIRE(verify::rel_diff(out.volume, in.volume) <= 1e-6);
      REQUIRE((out.centroid - in.centroid).norm() <= 1e-6 * body.diameter());
    }
  }
}
