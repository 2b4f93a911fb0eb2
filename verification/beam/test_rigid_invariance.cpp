// Rung `beam` — rigid-body invariance and node-order independence of the co-rotational beam.
//
// Claim: (1) a bonded pair moved rigidly (any translation, any rotation up to pi) from its creation pose feels
// zero force and zero moment, and zero damping force for any rigid velocity field; (2) from a deformed pose, a
// further rigid motion Q only rotates the loads (f -> Q f, m -> Q m); (3) the end loads are exactly
// equilibrated (sum of forces and of moments about the origin vanish); (4) swapping the node order (i, j) ->
// (j, i) at creation gives the same particle loads.
// Reference: exact properties of Crisfield's co-rotational kinematics (Crisfield 1990; MODEL.md §2.3): the
// element frame and local rotations depend on relative quantities only, and the shears balance the end moments
// over the current chord.
// Tolerances: all statements are exact in exact arithmetic. Round-off of the kinematics is a few ulps per
// quaternion product and triad column; forces are compared against the beam's own scales F = EA (100 % strain)
// and M = max EI(4+Phi)/(L0(1+Phi)) (1 rad), so kRoundoff-level (1e-13) relative residuals are the expectation; 100 random trials.
#include <catch2/catch.hpp>

#include "beam_fixtures.hpp"
#include "common/tolerance.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {

struct Pair {
  ParticleState s;
  bonds::Beam beam;
};

Pair random_pair(Rng& rng, bool keep_reverse = false) {
  Pair p;
  const double L0 = rng.uniform(0.5, 2.0);
  const Vec3 x0(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-1, 1));
  const Vec3 d = random_unit(rng);
  p.s.add(x0, random_rotation(rng), 2.0, Vec3(0.3, 0.5, 0.7), 0, Motion::free);
  p.s.add(x0 + L0 * d, random_rotation(rng), 3.0, Vec3(0.4, 0.6, 0.9), 0, Motion::free);
  bonds::BondFace f;
  f.i = keep_reverse ? 1 : 0;
  f.j = keep_reverse ? 0 : 1;
  f.b = rng.uniform(0.2, 1.0) * L0;
  f.area = f.b * rng.uniform(0.2, 1.0) * L0;
  f.centroid = x0 + 0.5 * L0 * d;
  f.normal = d;
  p.beam = bonds::make_beam(f, p.s, test_material(), Vec3::UnitZ(), keep_reverse);
  return p;
}

void deform(ParticleState& s, Rng& rng, double amp) {
  for (int a = 0; a < 2; ++a) {
    s.x[a] += amp * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    s.q[a] = rotation_vector(amp * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))) * s.q[a];
  }
}

void rigid_move(ParticleState& s, const Quat& Q, const Vec3& t) {
  for (std::size_t a = 0; a < s.size(); ++a) {
    s.x[a] = Q * s.x[a] + t;
    s.q[a] = Q * s.q[a];
  }
}

bonds::EndLoads loads_of(const bonds::Beam& b, const ParticleState& s) {
  return bonds::elastic_end_loads(b, s.x[b.i], s.q[b.i], s.x[b.j], s.q[b.j]);
}

}  // namespace

TEST_CASE("rigid motion of an undeformed pair gives zero loads", "[beam][invariance]") {
  Rng rng(11);
  double worst_f = 0, worst_m = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Pair p = random_pair(rng);
    const Quat Q = random_rotation(rng);
    rigid_move(p.s, Q, Vec3(rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-100, 100)));
    const auto L = loads_of(p.beam, p.s);
    const double F = p.beam.E * p.beam.sec.A, M = std::max(p.beam.k2_d, p.beam.k3_d);
    worst_f = std::max({worst_f, L.f1.norm() / F, L.f2.norm() / F});
    worst_m = std::max({worst_m, L.m1.norm() / M, L.m2.norm() / M});
  }
  INFO("worst relative force " << worst_f << ", moment " << worst_m);
  // Translations of 100 m on beams of ~1 m lose ~2 digits of the chord: kRoundoff * 100.
  CHECK(worst_f < 100 * kRoundoff);
  CHECK(worst_m < kRoundoff);
}

TEST_CASE("rotation by nearly pi and rigid velocities: no force, no damping", "[beam][invariance]") {
  Rng rng(12);
  for (int trial = 0; trial < 50; ++trial) {
    Pair p = random_pair(rng);
    bonds::BeamSetOptions opt;  // stiffness-proportional damping, zeta = 0.75
    bonds::BeamSet set({p.beam}, p.s, opt);
    // Rotation by pi - 1e-9 about a random axis: the quaternion sign choice q0 >= 0 is exercised.
    const Vec3 axis = random_unit(rng);
    rigid_move(p.s, Quat(Eigen::AngleAxisd(M_PI - 1e-9, axis)), Vec3(1, 2, 3));
    const Vec3 V(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const Vec3 W(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    for (int a = 0; a < 2; ++a) {
      p.s.v[a] = V + W.cross(p.s.x[a]);
      p.s.omega[a] = W;
    }
    beam_loads(set, p.s);
    const double F = p.beam.E * p.beam.sec.A, M = std::max(p.beam.k2_d, p.beam.k3_d);
    // Damping forces are beta K d' with beta ~ 1e-4 s and |d'| = 0 up to round-off of V, W x x (~ 10 m/s).
    for (int a = 0; a < 2; ++a) {
      CHECK(p.s.force[a].norm() / F < 10 * kRoundoff);
      CHECK(p.s.torque[a].norm() / M < 10 * kRoundoff);
    }
  }
}

TEST_CASE("deformed pair: loads rotate with a rigid motion and are equilibrated", "[beam][invariance]") {
  Rng rng(13);
  for (int trial = 0; trial < 100; ++trial) {
    Pair p = random_pair(rng);
    deform(p.s, rng, 0.05);
    const auto L = loads_of(p.beam, p.s);
    const double scale = std::max({L.f1.norm(), L.m1.norm() / p.beam.L0, L.m2.norm() / p.beam.L0});
    // Equilibrium: sum of forces and moments about the origin.
    const Vec3 sf = L.f1 + L.f2;
    const Vec3 sm = L.m1 + L.m2 + p.s.x[0].cross(L.f1) + p.s.x[1].cross(L.f2);
    const double lever = std::max(p.s.x[0].norm(), p.s.x[1].norm()) + p.beam.L0;
    CHECK(sf.norm() / scale < kRoundoff);
    CHECK(sm.norm() / (scale * lever) < kRoundoff);

    const Quat Q = random_rotation(rng);
    ParticleState moved = p.s;
    rigid_move(moved, Q, Vec3(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)));
    const auto LQ = loads_of(p.beam, moved);
    CHECK((LQ.f1 - Q * L.f1).norm() / scale < 10 * kRoundoff);
    CHECK((LQ.f2 - Q * L.f2).norm() / scale < 10 * kRoundoff);
    CHECK((LQ.m1 - Q * L.m1).norm() / (scale * p.beam.L0) < 10 * kRoundoff);
    CHECK((LQ.m2 - Q * L.m2).norm() / (scale * p.beam.L0) < 10 * kRoundoff);
  }
}

TEST_CASE("swapping node order changes nothing", "[beam][invariance]") {
  Rng rng(14);
  for (int trial = 0; trial < 100; ++trial) {
    const std::uint64_t seed = 1000 + trial;
    Rng r1(seed), r2(seed);
    Pair fwd = random_pair(r1, false);
    Pair rev = random_pair(r2, true);
    REQUIRE(fwd.beam.i == 0);
    REQUIRE(rev.beam.i == 1);
    Rng d1(seed + 7), d2(seed + 7);
    deform(fwd.s, d1, 0.1);
    deform(rev.s, d2, 0.1);
    const auto A = loads_of(fwd.beam, fwd.s);  // node 1 = particle 0
    const auto B = loads_of(rev.beam, rev.s);  // node 1 = particle 1
    const double scale = std::max(A.f1.norm(), A.m1.norm() / fwd.beam.L0);
    CHECK((A.f1 - B.f2).norm() / scale < kRoundoff);
    CHECK((A.f2 - B.f1).norm() / scale < kRoundoff);
    CHECK((A.m1 - B.m2).norm() / (scale * fwd.beam.L0) < kRoundoff);
    CHECK((A.m2 - B.m1).norm() / (scale * fwd.beam.L0) < kRoundoff);
  }
}

TEST_CASE("element triad stays orthonormal under large motion", "[beam][invariance]") {
  Rng rng(15);
  for (int trial = 0; trial < 100; ++trial) {
    Pair p = random_pair(rng);
    deform(p.s, rng, 0.5);  // large relative rotations (up to ~0.8 rad)
    const auto k = bonds::beam_kinematics(p.beam, p.s.x[0], p.s.q[0], p.s.x[1], p.s.q[1]);
    CHECK((k.E.transpose() * k.E - Mat3::Identity()).norm() < kRoundoff);
    CHECK(k.E.determinant() == Approx(1.0).epsilon(kRoundoff));
  }
}
