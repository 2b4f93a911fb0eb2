// needs: integrate
// Rung `contact` — prescribed bodies posed from kept rotations, their world shapes placed on demand
// (geometry/prescribed_poses.hpp, ConvexPolyhedron::rotate_into / place_rotated_into; lib/MODEL.md §6.4).
//
// Claims and references:
//  1. rotate_into(q) then place_rotated_into(x) writes the vertices, normals, offsets and box that transform_into
//     (Pose{x, q}) writes, bit for bit, for random convex rubble and floe prisms at random poses. Reference:
//     transform_into (the posing every other body gets). A placement that rounded differently (x + R v summed
//     in another order, normals re-rotated, a box grown from translated extents in another way) differs in some
//     last bit over the 200 shapes × 5 translations tried.
//  2. PrescribedPoses::pose gives a prescribed body the box of its fully posed shape bit for bit at every
//     translation (rounding of x + r is monotone in r, so min/max commute with adding x), and make_current gives the
//     fully posed world shape. Reference: transform_into at the same pose.
//  3. Contacts with prescribed bodies see current shapes: a kinematic box translating into a free box, a kinematic
//     box spinning against another free box (q changes every step: rotations rebuilt), and a free box sliding onto
//     a fixed box (no gravity, 400 steps), with PrescribedPoses on and off (off: every body posed in full) give the
//     same positions, orientations and velocities bit for bit. Reference: the run posed in full. A contact model
//     that read a lagging world shape (no make_current before the narrow phase) feels the kinematic box where it
//     was first placed, and the free boxes move differently.
#include <catch2/catch.hpp>

#include <cstring>

#include "../geometry/random_polyhedra.hpp"
#include "contact_scene.hpp"
#include "core/rng.hpp"
#include "geometry/posed_shapes.hpp"

using namespace ridgedem;

namespace {

bool same(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

bool same_shape(const geometry::ConvexPolyhedron& a, const geometry::ConvexPolyhedron& b) {
  if (a.num_vertices() != b.num_vertices() || a.num_faces() != b.num_faces()) return false;
  for (int k = 0; k < a.num_vertices(); ++k)
    if (!same(a.vertex(k), b.vertex(k))) return false;
  for (int f = 0; f < a.num_faces(); ++f) {
    const double oa = a.offset(f), ob = b.offset(f);
    if (!same(a.normal(f), b.normal(f)) || std::memcmp(&oa, &ob, sizeof oa) != 0) return false;
  }
  return true;
}

bool same_box(const geometry::Aabb& a, const geometry::Aabb& b) { return same(a.lo, b.lo) && same(a.hi, b.hi); }

std::vector<geometry::ConvexPolyhedron> test_shapes(Rng& rng) {
  std::vector<geometry::ConvexPolyhedron> out;
  for (int k = 0; k < 150; ++k)
    out.push_back(testing::random_rubble(rng, 6 + k % 13, Vec3(0.3, 0.2, 0.1) * (1.0 + rng.uniform())));
  for (int k = 0; k < 50; ++k) {
    const auto poly = testing::floe_polygon(rng, 0.1 + 0.2 * rng.uniform(), 0.2);
    out.push_back(geometry::ConvexPolyhedron::prism(poly, -0.05, 0.045));
  }
  return out;
}

struct Run {
  std::vector<Vec3> x, v, w;
  std::vector<Quat> q;
};

/// The three-pair scene of claim 3, 400 steps; `kept`: PrescribedPoses on (the default) or off.
Run contact_run(bool kept) {
  integrate::System sys;
  sys.environment.gravity = Vec3::Zero();
  const double rho = 900.0;
  const Vec3 h(0.1, 0.1, 0.1);
  // Pair 1: kinematic box at 0.5 m/s in x toward a free box 1 mm away.
  verify::add_body(sys, verify::posed_box(h, Vec3(0, 0, 0)), rho, Motion::kinematic, Vec3(0.5, 0, 0));
  verify::add_body(sys, verify::posed_box(h, Vec3(0.201, 0.01, 0.005)), rho, Motion::free);
  // Pair 2: kinematic box spinning about z at 2 rad/s, a free box slightly overlapping its corner sweep.
  verify::add_body(sys, verify::posed_box(h, Vec3(0, 1, 0)), rho, Motion::kinematic, Vec3::Zero(), Vec3(0, 0, 2.0));
  verify::add_body(sys, verify::posed_box(h, Vec3(0.205, 1.0, 0.003)), rho, Motion::free);
  // Pair 3: a free box sliding at 0.3 m/s onto a fixed, tilted box.
  verify::add_body(sys, verify::posed_box(h, Vec3(0, 2, 0), Quat(Eigen::AngleAxisd(0.2, Vec3::UnitY()))), rho,
                   Motion::fixed);
  verify::add_body(sys, verify::posed_box(h, Vec3(-0.225, 2.01, 0.02)), rho, Motion::free, Vec3(0.3, 0, 0));
  contact::ContactParams cp;
  cp.k_v = 1e8;  // N/m^3 (the Voronoi box's value): overlaps of ~1e-3 m
  cp.friction = 0.3;
  verify::add_contact(sys, cp);
  sys.shapes->prescribed.set_enabled(kept);
  integrate::Simulation sim(std::move(sys), verify::sim_params(2e-4));
  for (int k = 0; k < 400; ++k) sim.step();
  const ParticleState& s = sim.system().state;
  return {s.x, s.v, s.omega, s.q};
}

}  // namespace

TEST_CASE("placing kept rotations is transform_into bit for bit", "[contact][poses]") {
  Rng rng(20261222);
  int checked = 0;
  for (const auto& body : test_shapes(rng)) {
    const Quat q = testing::random_rotation(rng);
    std::vector<Vec3> rot(static_cast<std::size_t>(body.num_rotated()));
    body.rotate_into(q, rot.data());
    for (int t = 0; t < 5; ++t) {
      const Vec3 x(rng.uniform(-20, 20), rng.uniform(-5, 5), rng.uniform(-0.2, 0.2));
      geometry::ConvexPolyhedron full, placed;
      geometry::Aabb bf, bp;
      body.transform_into(Pose{x, q}, full, &bf);
      body.place_rotated_into(x, rot.data(), placed, &bp);
      REQUIRE(same_shape(full, placed));
      REQUIRE(same_box(bf, bp));
      ++checked;
    }
  }
  REQUIRE(checked == 1000);
}

TEST_CASE("prescribed bodies: boxes every step, world shapes on demand, as if posed in full", "[contact][poses]") {
  Rng rng(7);
  geometry::PosedShapes ps;
  ParticleState s;
  for (const auto& body : test_shapes(rng)) {
    ps.body.push_back(body);
    const std::int32_t id = static_cast<std::int32_t>(ps.body.size() - 1);
    s.add(Vec3(rng.uniform(-9, 9), rng.uniform(-9, 9), 0), testing::random_rotation(rng), 1.0, Vec3::Ones(), id,
          id % 3 == 0 ? Motion::fixed : Motion::kinematic);
  }
  ps.world.resize(s.size());
  ps.aabb.resize(s.size());
  ps.prescribed.reset(s, ps.body);
  for (int step = 0; step < 4; ++step) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.motion[i] == Motion::kinematic) s.x[i] += Vec3(0.013 * (step + 1), -0.007, 0.0);
      if (i % 5 == 0 && step == 2) s.q[i] = testing::random_rotation(rng);  // some turn: rotations rebuilt
    }
    for (std::size_t i = 0; i < s.size(); ++i) ps.pose(s, i);
    for (std::size_t i = 0; i < s.size(); ++i) {
      geometry::ConvexPolyhedron full;
      geometry::Aabb bf;
      ps.body[s.shape[i]].transform_into(s.pose(i), full, &bf);
      REQUIRE(same_box(ps.aabb[i], bf));
      if (s.motion[i] == Motion::kinematic) REQUIRE_FALSE(ps.prescribed.current(s, i));  // it moved: lags
      ps.make_current(s, i);
      REQUIRE(ps.prescribed.current(s, i));
      REQUIRE(same_shape(ps.world[i], full));
    }
  }
}

TEST_CASE("contacts with kinematic and fixed bodies are those of shapes posed in full", "[contact][poses]") {
  const Run kept = contact_run(true), full = contact_run(false);
  REQUIRE(kept.x.size() == full.x.size());
  for (std::size_t i = 0; i < kept.x.size(); ++i) {
    INFO("body " << i);
    REQUIRE(same(kept.x[i], full.x[i]));
    REQUIRE(same(kept.v[i], full.v[i]));
    REQUIRE(same(kept.w[i], full.w[i]));
    REQUIRE(std::memcmp(kept.q[i].coeffs().data(), full.q[i].coeffs().data(), sizeof(double) * 4) == 0);
  }
  // The free boxes were pushed: the scene exercises each kind of contact (else the comparison says nothing).
  const Run rest = contact_run(true);
  REQUIRE(full.v[1].x() > 0.1);                       // pushed by the translating kinematic box
  REQUIRE(full.w[3].norm() + full.v[3].norm() > 1e-3);  // struck by the spinning one
  REQUIRE(std::abs(full.v[5].x() - 0.3) > 1e-3);      // stopped or deflected by the fixed box
  REQUIRE(same(rest.x[1], kept.x[1]));                 // and the run is deterministic
}
