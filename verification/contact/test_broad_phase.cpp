// Rung `contact` — the broad phase finds exactly the pairs brute force finds.
//
// Claim (broad_phase.hpp): at every rebuild the candidate list equals, as a sorted set, the all-pairs brute
// force over the AABBs inflated by skin/2 (minus pairs of two non-free bodies and excluded pairs); between
// rebuilds every pair whose CURRENT AABBs overlap is in the list (the Verlet-skin guarantee), and the
// list is sorted and unique. Scenes: random boxes and thin plates moving and spinning (many rebuilds), a
// thin, wide "floe-like" layer (50 m x 50 m x 0.5 m) plus huge walls (large-body path), fixed and kinematic
// bodies, and an exclusion predicate. Exact set equality: no tolerance.
#include <catch2/catch.hpp>
#include <algorithm>

#include "contact/broad_phase.hpp"
#include "contact/contact_history.hpp"
#include "core/rng.hpp"

using namespace ridgedem;
using namespace ridgedem::contact;

namespace {
Quat random_rotation(Rng& rng) {
  return Quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
}

std::vector<std::uint64_t> brute(const ParticleState& s, const std::vector<geometry::Aabb>& box,
                                 const BroadPhase::Exclusion& ex) {
  std::vector<std::uint64_t> out;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(s.size()); ++i)
    for (std::int32_t j = i + 1; j < static_cast<std::int32_t>(s.size()); ++j) {
      if (!s.is_free(i) && !s.is_free(j)) continue;
      if (ex && ex(i, j)) continue;
      if (box[i].overlaps(box[j])) out.push_back(pair_key(i, j));
    }
  return out;
}

std::vector<geometry::Aabb> inflated(const geometry::PosedShapes& sh, double h) {
  auto b = sh.aabb;
  for (auto& a : b) {
    a.lo.array() -= h;
    a.hi.array() += h;
  }
  return b;
}

struct Scene {
  ParticleState s;
  geometry::PosedShapes shapes;
  std::vector<Vec3> v, w;
};

void run_scene(Scene& sc, double skin, double dt, int steps, const BroadPhase::Exclusion& ex, int min_rebuilds) {
  BroadPhase bp(skin);
  bp.set_exclusion(ex);
  int checked_rebuilds = 0;
  for (int step = 0; step < steps; ++step) {
    sc.shapes.update(sc.s);
    const bool rebuilt = bp.update(sc.s, sc.shapes);
    const auto& list = bp.pairs();
    REQUIRE(std::is_sorted(list.begin(), list.end()));
    REQUIRE(std::adjacent_find(list.begin(), list.end()) == list.end());
    if (rebuilt) {
      ++checked_rebuilds;
      REQUIRE(list == brute(sc.s, inflated(sc.shapes, 0.5 * skin), ex));
    }
    for (const auto k : brute(sc.s, sc.shapes.aabb, ex))
      REQUIRE(std::binary_search(list.begin(), list.end(), k));
    for (std::size_t i = 0; i < sc.s.size(); ++i) {
      if (sc.s.motion[i] == Motion::fixed) continue;
      sc.s.x[i] += dt * sc.v[i];
      const Vec3 th = dt * sc.w[i];
      const double a = th.norm();
      if (a > 0) sc.s.q[i] = (Quat(Eigen::AngleAxisd(a, th / a)) * sc.s.q[i]).normalized();
    }
  }
  REQUIRE(checked_rebuilds >= min_rebuilds);
  REQUIRE(bp.rebuilds() == checked_rebuilds);
}
}  // namespace

TEST_CASE("broad phase equals brute force in a random moving cloud", "[contact][broad]") {
  Rng rng(42);
  Scene sc;
  sc.shapes.body.push_back(geometry::ConvexPolyhedron::box(Vec3(0.1, 0.07, 0.05)));
  sc.shapes.body.push_back(geometry::ConvexPolyhedron::box(Vec3(0.2, 0.2, 0.02)));  // thin plate
  for (int k = 0; k < 300; ++k) {
    const int shape = k % 3 == 0 ? 1 : 0;
    const Motion m = k % 17 == 0 ? Motion::fixed : (k % 23 == 0 ? Motion::kinematic : Motion::free);
    sc.s.add(Vec3(rng.uniform(0, 3), rng.uniform(0, 3), rng.uniform(0, 1.5)), random_rotation(rng), 1.0,
             Vec3::Ones(), shape, m);
    sc.v.push_back(Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
    sc.w.push_back(Vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)));
  }
  // Exclude an arbitrary deterministic subset, as bonds would for intact beams.
  const BroadPhase::Exclusion ex = [](std::int32_t i, std::int32_t j) { return (i + 3 * j) % 7 == 0; };
  run_scene(sc, 0.04, 2e-3, 300, ex, 5);
}

TEST_CASE("broad phase equals brute force in a thin wide layer with huge walls", "[contact][broad]") {
  Rng rng(7);
  Scene sc;
  sc.shapes.body.push_back(geometry::ConvexPolyhedron::box(Vec3(0.25, 0.25, 0.25)));
  sc.shapes.body.push_back(geometry::ConvexPolyhedron::box(Vec3(30, 0.5, 1.0)));   // side wall
  sc.shapes.body.push_back(geometry::ConvexPolyhedron::box(Vec3(5, 30, 1.0)));     // rigid floe
  for (int ix = 0; ix < 60; ++ix)
    for (int iy = 0; iy < 60; ++iy) {
      const Vec3 x(0.8 * ix + rng.uniform(-0.1, 0.1), 0.8 * iy + rng.uniform(-0.1, 0.1), rng.uniform(-0.05, 0.05));
      sc.s.add(x, random_rotation(rng), 1.0, Vec3::Ones(), 0, Motion::free);
      sc.v.push_back(Vec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-0.1, 0.1)));
      sc.w.push_back(Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
    }
  sc.s.add(Vec3(24, -0.6, 0), Quat::Identity(), 1.0, Vec3::Ones(), 1, Motion::fixed);
  sc.s.add(Vec3(24, 47.9, 0), Quat::Identity(), 1.0, Vec3::Ones(), 1, Motion::fixed);
  sc.s.add(Vec3(52, 24, 0), Quat::Identity(), 1.0, Vec3::Ones(), 2, Motion::kinematic);
  for (int k = 0; k < 3; ++k) {
    sc.v.push_back(Vec3(k == 2 ? -1.0 : 0.0, 0, 0));
    sc.w.push_back(Vec3::Zero());
  }
  BroadPhase probe(0.1);
  sc.shapes.update(sc.s);
  probe.update(sc.s, sc.shapes);
  REQUIRE(probe.num_large() == 3);
  run_scene(sc, 0.1, 5e-3, 60, {}, 3);
}
