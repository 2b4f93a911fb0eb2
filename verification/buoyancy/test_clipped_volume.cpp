// Rung `buoyancy` — the buoyancy force of randomly posed polyhedra equals rho_w g × the exact clipped volume.
//
// Claim: hydro::Buoyancy gives F = rho_w g V_s e_z and torque (c_b − x) × F, with V_s, c_b the volume and
// centroid of the part of the posed polyhedron below z = z_w, for random convex polyhedra (boxes, prisms of
// random convex polygons, irregular octahedra) at random poses crossing the water plane, fully submerged and dry.
// Independent reference (in this test): the polyhedron is fanned into tetrahedra from its vertex mean and each
// tetrahedron is cut by the plane in closed form (0/4 vertices below: nothing/all; 1 below: the corner
// tetrahedron; 3 below: whole minus the corner tetrahedron above; 2 below: a triangular prism, split into three
// tetrahedra). No code shared with geometry::clip_by_plane (which clips faces and integrates by divergence).
// Exactness: both are exact up to round-off; tolerance kAccumulated × 100 relative to the body volume
// (O(100) tetrahedra, coordinates up to 10 body sizes from the origin) on volume, force and torque.
// The buoyancy potential U_b = rho_w g V_s (z_w − c_b,z) is checked against the same reference, and its
// derivative with respect to a vertical shift against −F_z by central differences (O(h²), h = 1e-5 m).
#include <catch2/catch.hpp>
#include <cmath>

#include "common/tolerance.hpp"
#include "core/rng.hpp"
#include "geometry/mass_properties.hpp"
#include "hydro/buoyancy.hpp"

using namespace ridgedem;
using namespace ridgedem::geometry;

namespace {

struct Part {
  double volume = 0.0;
  Vec3 moment = Vec3::Zero();  // ∫ x dV
  void add_tet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const double v = std::abs((b - a).cross(c - a).dot(d - a)) / 6.0;
    volume += v;
    moment += v * (a + b + c + d) / 4.0;
  }
};

/// Part of tetrahedron (p0..p3) with z <= zw, added to `out`.
void clip_tet(const std::array<Vec3, 4>& p, double zw, Part& out) {
  std::array<int, 4> below{}, above{};
  int nb = 0, na = 0;
  for (int i = 0; i < 4; ++i) (p[i].z() <= zw ? below[nb++] : above[na++]) = i;
  auto cut = [&](int i, int j) {
    const double t = (zw - p[i].z()) / (p[j].z() - p[i].z());
    return Vec3(p[i] + t * (p[j] - p[i]));
  };
  if (nb == 0) return;
  if (nb == 4) {
    out.add_tet(p[0], p[1], p[2], p[3]);
    return;
  }
  if (nb == 1) {
    const int a = below[0];
    out.add_tet(p[a], cut(a, above[0]), cut(a, above[1]), cut(a, above[2]));
    return;
  }
  if (nb == 3) {
    Part whole, corner;
    whole.add_tet(p[0], p[1], p[2], p[3]);
    const int c = above[0];
    corner.add_tet(p[c], cut(c, below[0]), cut(c, below[1]), cut(c, below[2]));
    out.volume += whole.volume - corner.volume;
    out.moment += whole.moment - corner.moment;
    return;
  }
  // nb == 2: prism with triangles (a, a_c, a_d) and (b, b_c, b_d), lateral edges a-b, a_c-b_c, a_d-b_d.
  const int a = below[0], b = below[1], c = above[0], d = above[1];
  const Vec3 A0 = p[a], A1 = cut(a, c), A2 = cut(a, d), B0 = p[b], B1 = cut(b, c), B2 = cut(b, d);
  out.add_tet(A0, A1, A2, B0);
  out.add_tet(A1, A2, B0, B1);
  out.add_tet(A2, B0, B1, B2);
}

Part reference_below(const ConvexPolyhedron& poly, double zw) {
  const Vec3 o = poly.vertex_mean();
  Part part;
  for (int f = 0; f < poly.num_faces(); ++f) {
    const Vec3& v0 = poly.vertex(poly.face_vertex(f, 0));
    for (int k = 1; k + 1 < poly.face_size(f); ++k)
      clip_tet({o, v0, poly.vertex(poly.face_vertex(f, k)), poly.vertex(poly.face_vertex(f, k + 1))}, zw, part);
  }
  return part;
}

Quat random_rotation(Rng& rng) {
  return Quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
}

ConvexPolyhedron random_shape(Rng& rng, int kind) {
  switch (kind % 3) {
    case 0:
      return ConvexPolyhedron::box(Vec3(rng.uniform(0.1, 1.0), rng.uniform(0.1, 1.0), rng.uniform(0.1, 1.0)));
    case 1: {  // prism of a random convex polygon (points on an ellipse at sorted random angles)
      const int m = 3 + static_cast<int>(rng.below(8));
      std::vector<double> ang(m);
      for (auto& a : ang) a = rng.uniform(0, 2 * M_PI);
      std::sort(ang.begin(), ang.end());
      std::vector<Vec2> poly;
      const double rx = rng.uniform(0.3, 1.0), ry = rng.uniform(0.3, 1.0);
      for (double a : ang) poly.emplace_back(rx * std::cos(a), ry * std::sin(a));
      // Drop near-duplicate angles (degenerate edges) by requiring a minimum gap; retry otherwise.
      for (int i = 0; i < m; ++i)
        if (std::fmod(ang[(i + 1) % m] - ang[i] + 2 * M_PI, 2 * M_PI) < 0.15) return random_shape(rng, kind);
      double area2 = 0;
      for (int i = 0; i < m; ++i) area2 += poly[i].x() * poly[(i + 1) % m].y() - poly[(i + 1) % m].x() * poly[i].y();
      if (area2 < 0.2) return random_shape(rng, kind);
      return ConvexPolyhedron::prism(poly, -rng.uniform(0.1, 0.5), rng.uniform(0.1, 0.5));
    }
    default: {  // irregular octahedron
      const double a = rng.uniform(0.2, 1), b = rng.uniform(0.2, 1), c = rng.uniform(0.2, 1);
      const std::vector<Vec3> v = {{a, 0, 0}, {-a, 0, 0}, {0, b, 0}, {0, -b, 0}, {0, 0, c}, {0, 0, -c}};
      const std::vector<std::vector<int>> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                               {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
      return ConvexPolyhedron::from_faces(v, f, "octahedron");
    }
  }
}

}  // namespace

TEST_CASE("buoyancy equals rho_w g times the exact clipped volume for random posed polyhedra", "[buoyancy]") {
  const double rho_w = 1000.0, g = 9.81;
  Rng rng(20261213);
  int crossing = 0, submerged = 0, dry = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const auto pf = principal_form(random_shape(rng, trial));
    PosedShapes shapes;
    shapes.body.push_back(pf.body);
    ParticleState s;
    const double zw = rng.uniform(-3, 3);
    const Vec3 x(rng.uniform(-10, 10), rng.uniform(-10, 10), zw + rng.uniform(-1.2, 1.2));
    s.add(x, random_rotation(rng), 1.0, pf.mass.principal_moments, 0, Motion::free);
    shapes.update(s);
    hydro::WaterParams w;
    w.enabled = true;
    w.rho_w = rho_w;
    w.level = zw;
    hydro::Buoyancy b(&shapes, &s, w, g);
    b.accumulate(ForceContext{}, s);

    const Part ref = reference_below(shapes.world[0], zw);
    const double V = pf.mass.volume;
    const double tol = verify::kAccumulated * 100;  // O(100) tets, coordinates ~10 body sizes from the origin
    const Vec3 F_ref(0, 0, rho_w * g * ref.volume);
    REQUIRE((s.force[0] - F_ref).norm() <= tol * rho_w * g * V);
    const Vec3 cb = ref.volume > 0 ? Vec3(ref.moment / ref.volume) : x;
    const Vec3 T_ref = (cb - x).cross(F_ref);
    const double L = shapes.world[0].diameter();
    REQUIRE((s.torque[0] - T_ref).norm() <= tol * rho_w * g * V * L);
    if (ref.volume <= 0) ++dry;
    else if (ref.volume >= V * (1 - 1e-12)) ++submerged;
    else ++crossing;

    EnergyLedger e;
    b.add_to_ledger(e);
    const double U_ref = rho_w * g * (ref.volume * zw - ref.moment.z());
    REQUIRE(std::abs(e.buoyancy_potential - U_ref) <= tol * rho_w * g * V * (L + std::abs(zw)));

    // dU/dz = −F_z (the force is the potential's negative gradient): central difference, error O(h²).
    if (ref.volume > 0 && ref.volume < V * (1 - 1e-12)) {
      const double h = 1e-5;
      double U[2];
      for (int k = 0; k < 2; ++k) {
        ParticleState t = s;
        t.x[0].z() += (k ? h : -h);
        shapes.update(t);
        hydro::Buoyancy bt(&shapes, &t, w, g);
        EnergyLedger et;
        bt.add_to_ledger(et);
        U[k] = et.buoyancy_potential;
      }
      // Central-difference error: h² U'''/6 with U''' ~ rho_w g |dA_wp/dz| ~ rho_w g L; round-off of U / h.
      REQUIRE(std::abs(-(U[1] - U[0]) / (2 * h) - s.force[0].z()) <=
              rho_w * g * (h * h * L + 1e-10 * V * (L + std::abs(zw)) / h) + 1e-6 * s.force[0].z());
    }
  }
  WARN("crossing " << crossing << ", submerged " << submerged << ", dry " << dry);
  REQUIRE(crossing > 150);
  REQUIRE(submerged > 10);
  REQUIRE(dry > 10);
}
