// Rung `geometry` — mass properties of convex polyhedra.
//
// Claim: volume, centroid and inertia tensor (about the centroid) from the divergence-theorem fan are exact
// for box, tetrahedron, triangular prism and regular hexagonal prism, and invariant under rigid motions
// (volume, principal moments) or covariant (centroid, tensor: I' = R I Rᵀ).
// References (closed forms): box  I_xx = V(b²+c²)/12 (full edges a,b,c); regular tetrahedron of edge a:
//   V = a³/(6√2), I = V a²/20 about every centroidal axis; right prism of a triangle / regular hexagon of side s,
//   height t: V = A t, I_zz = polar moment of the polygon × t, I_xx = I_yy = (I_polygon,x + A t²/12) t.
//   Regular hexagon (side s): A = 3√3 s²/2, I_x = I_y = 5√3 s⁴/16.
// Tolerance: kAccumulated (1e-12 relative) — the fan sums O(50) exactly-representable products, so the error is
// pure round-off; any error in the formulas is O(1).
#include <catch2/catch.hpp>
#include <cmath>

#include "common/tolerance.hpp"
#include "core/rng.hpp"
#include "geometry/mass_properties.hpp"

using namespace ridgedem;
using namespace ridgedem::geometry;
using verify::kAccumulated;

namespace {
Quat random_rotation(Rng& rng) {
  Quat q(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return q.normalized();
}
void check_tensor(const Mat3& a, const Mat3& b, double scale) {
  REQUIRE((a - b).norm() <= kAccumulated * scale);
}
}  // namespace

TEST_CASE("box mass properties are exact and rigid-motion covariant", "[geometry][mass]") {
  const double a = 2.0, b = 0.7, c = 0.3;
  const auto box = ConvexPolyhedron::box(Vec3(a / 2, b / 2, c / 2));
  const auto mp = mass_properties(box);
  const double V = a * b * c;
  REQUIRE(verify::rel_diff(mp.volume, V) < kAccumulated);
  REQUIRE(mp.centroid.norm() < kAccumulated * a);
  Mat3 I = Vec3(V * (b * b + c * c) / 12, V * (a * a + c * c) / 12, V * (a * a + b * b) / 12).asDiagonal();
  check_tensor(mp.inertia, I, I.norm());

  Rng rng(7);
  for (int k = 0; k < 20; ++k) {
    const Pose P{Vec3(rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-100, 100)), random_rotation(rng)};
    const auto moved = mass_properties(box.transformed(P));
    REQUIRE(verify::rel_diff(moved.volume, V) < kAccumulated * 100);  // ×100: coordinates of magnitude 100 m
    REQUIRE((moved.centroid - P.x).norm() < kAccumulated * 100 * 100);
    const Mat3 R = P.q.toRotationMatrix();
    check_tensor(moved.inertia, R * I * R.transpose(), I.norm() * 1e4);  // cancellation of (100 m)² terms
  }
}

TEST_CASE("regular tetrahedron", "[geometry][mass]") {
  const double s = 1.0 / std::sqrt(2.0);
  // Vertices of a regular tetrahedron with edge a = 2 (alternate cube corners).
  const std::vector<Vec3> v = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  const std::vector<std::vector<int>> f = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  const auto tet = ConvexPolyhedron::from_faces(v, f, "tet");
  const auto mp = mass_properties(tet);
  const double a = 2.0 * std::sqrt(2.0);
  const double V = a * a * a / (6 * std::sqrt(2.0));
  REQUIRE(verify::rel_diff(mp.volume, V) < kAccumulated);
  REQUIRE(mp.centroid.norm() < kAccumulated);
  check_tensor(mp.inertia, Mat3::Identity() * V * a * a / 20, V * a * a);
  (void)s;
}

TEST_CASE("triangular and regular hexagonal prisms", "[geometry][mass]") {
  const double t = 0.4;
  {  // right triangle legs p, r in xy: centroid (p/3, r/3), A = pr/2, I_x(centroid) = p r³/36, I_y = r p³/36
    const double p = 1.2, r = 0.5;
    const std::vector<Vec2> tri = {{0, 0}, {p, 0}, {0, r}};
    const auto pr = ConvexPolyhedron::prism(tri, -0.1, -0.1 + t);
    const auto mp = mass_properties(pr);
    const double A = p * r / 2, V = A * t;
    REQUIRE(verify::rel_diff(mp.volume, V) < kAccumulated);
    REQUIRE((mp.centroid - Vec3(p / 3, r / 3, -0.1 + t / 2)).norm() < kAccumulated);
    const double Ix = p * r * r * r / 36, Iy = r * p * p * p / 36, Ixy = -p * p * r * r / 72;  // product ∫xy dA
    Mat3 I;
    I << (Ix + A * t * t / 12) * t, -Ixy * t, 0, -Ixy * t, (Iy + A * t * t / 12) * t, 0, 0, 0, (Ix + Iy) * t;
    check_tensor(mp.inertia, I, I.norm());
  }
  {
    const double s = 0.3;
    std::vector<Vec2> hex;
    for (int k = 0; k < 6; ++k) hex.emplace_back(s * std::cos(k * M_PI / 3), s * std::sin(k * M_PI / 3));
    const auto pr = ConvexPolyhedron::prism(hex, 0.0, t);
    const auto mp = mass_properties(pr);
    const double A = 3 * std::sqrt(3.0) * s * s / 2, V = A * t, Ip = 5 * std::sqrt(3.0) * s * s * s * s / 16;
    REQUIRE(verify::rel_diff(mp.volume, V) < kAccumulated);
    REQUIRE((mp.centroid - Vec3(0, 0, t / 2)).norm() < kAccumulated);
    Mat3 I = Vec3((Ip + A * t * t / 12) * t, (Ip + A * t * t / 12) * t, 2 * Ip * t).asDiagonal();
    check_tensor(mp.inertia, I, I.norm());
  }
}

TEST_CASE("principal form recovers a diagonal inertia and the original pose", "[geometry][mass]") {
  Rng rng(11);
  const auto box = ConvexPolyhedron::box(Vec3(1.0, 0.5, 0.2));
  const Pose P{Vec3(3, -2, 1), random_rotation(rng)};
  const auto pf = principal_form(box.transformed(P));
  REQUIRE(pf.mass.centroid.norm() < kAccumulated);
  const Mat3 off = pf.mass.inertia - Mat3(pf.mass.inertia.diagonal().asDiagonal());
  REQUIRE(off.norm() < kAccumulated * pf.mass.inertia.norm());
  REQUIRE((pf.pose.x - P.x).norm() < kAccumulated * 10);
  REQUIRE(std::abs(pf.pose.q.norm() - 1.0) < kAccumulated);
}

TEST_CASE("invalid shapes are refused with a message", "[geometry][mass]") {
  const std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  // inward-oriented faces
  const std::vector<std::vector<int>> bad = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const std::vector<std::vector<int>> inward = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  REQUIRE_NOTHROW(ConvexPolyhedron::from_faces(v, bad, "ok"));
  REQUIRE_THROWS_WITH(ConvexPolyhedron::from_faces(v, inward, "tetA"), Catch::Contains("tetA"));
}
