// needs: overlap integrate
// Rung `contact` — pairs proven apart skip the narrow phase exactly (contact/apart_certificate.hpp).
//
// Claim: the skip (ContactParams::skip_apart, default on) is conservative and exact: a run with it gives the same
// bits as a run without it — positions, orientations, velocities, forces of every step, every contact record's
// history, the dissipation totals — and the same contact onset step. A skip that is not conservative (a gap or a
// travel bound too large, a rotation left out) skips the step where the pair first touches, which shows as a
// later onset and different bits. No tolerance: the comparison is of bits.
// Scenes: (1) a box approaching a fixed wall at a known speed from a known gap: the onset step is also checked
// against the kinematics, n* = the first n with v n dt > gap (gap chosen half a step's travel off an integer
// number of steps, so round-off cannot move it); (2) a long plank spinning next to a box at rest, reached by its
// corner's rotation only (the translation bound alone would be wrong); (3) 300 steps of the 512-cell Voronoi
// box (bench/data/README.md) with a small skin: many apart pairs, broad-phase rebuilds, contacts opening and closing.
// In each scene the skip must actually have been taken (skipped pairs > 0), or the test would prove nothing.
#include <catch2/catch.hpp>
#include <cstring>

#include "contact_scene.hpp"
#include "voronoi_box_scene.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }
bool same_bits(const Quat& a, const Quat& b) { return std::memcmp(a.coeffs().data(), b.coeffs().data(), 32) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Every field that the physics carries from step to step, of two runs, bit for bit.
void require_same(const integrate::Simulation& a, const integrate::Simulation& b, const contact::ContactModel& ca,
                  const contact::ContactModel& cb) {
  const auto &sa = a.system().state, &sb = b.system().state;
  REQUIRE(sa.size() == sb.size());
  for (std::size_t k = 0; k < sa.size(); ++k) {
    INFO("body " << k);
    REQUIRE(same_bits(sa.x[k], sb.x[k]));
    REQUIRE(same_bits(sa.q[k], sb.q[k]));
    REQUIRE(same_bits(sa.v[k], sb.v[k]));
    REQUIRE(same_bits(sa.omega[k], sb.omega[k]));
    REQUIRE(same_bits(sa.force[k], sb.force[k]));
    REQUIRE(same_bits(sa.torque[k], sb.torque[k]));
  }
  const auto &ra = ca.history().records(), &rb = cb.history().records();
  REQUIRE(ra.size() == rb.size());
  for (std::size_t k = 0; k < ra.size(); ++k) {
    INFO("record " << k);
    REQUIRE(ra[k].key == rb[k].key);
    REQUIRE(ra[k].touching == rb[k].touching);
    REQUIRE(ra[k].hint.first_cut == rb[k].hint.first_cut);
    REQUIRE(same_bits(ra[k].v_p, rb[k].v_p));
    REQUIRE(same_bits(ra[k].a_ref, rb[k].a_ref));
    REQUIRE(same_bits(ra[k].f_t, rb[k].f_t));
    REQUIRE(same_bits(ra[k].volume, rb[k].volume));
    REQUIRE(same_bits(ra[k].f_rest, rb[k].f_rest));
    REQUIRE(same_bits(ra[k].stored, rb[k].stored));
  }
  REQUIRE(same_bits(ca.dissipated_viscous(), cb.dissipated_viscous()));
  REQUIRE(same_bits(ca.dissipated_friction(), cb.dissipated_friction()));
  REQUIRE(same_bits(ca.dissipated_plastic(), cb.dissipated_plastic()));
}

struct Run {
  std::unique_ptr<integrate::Simulation> sim;
  contact::ContactModel* cm = nullptr;
};

contact::ContactParams pair_params(bool skip) {
  contact::ContactParams p;
  p.law = "volume_potential";
  p.k_v = 1e8;
  p.damping_ratio = 0.1;
  p.friction = 0.3;
  p.skin = 0.004;
  p.skip_apart = skip;
  return p;
}

/// Steps both runs together, comparing all bits after every step; returns the first step (1-based) with a
/// force-carrying contact (0 if none) and the skipped pairs of the skipping run.
std::pair<int, std::size_t> step_together(Run& on, Run& off, int steps) {
  int onset = 0;
  std::size_t skipped = 0;
  for (int n = 1; n <= steps; ++n) {
    on.sim->step();
    off.sim->step();
    require_same(*on.sim, *off.sim, *on.cm, *off.cm);
    REQUIRE(off.cm->skipped_apart() == 0);
    skipped += on.cm->skipped_apart();
    if (onset == 0 && off.cm->carrying_contacts() > 0) onset = n;
  }
  return {onset, skipped};
}

/// The contact model (skip on or off) and a Simulation at dt without the guard, on `sys`.
Run start(integrate::System sys, bool skip, double dt) {
  Run r;
  r.cm = add_contact(sys, pair_params(skip));
  auto sp = sim_params(dt);
  sp.guard.enabled = false;
  r.sim = std::make_unique<integrate::Simulation>(std::move(sys), sp);
  return r;
}

}  // namespace

TEST_CASE("a box approaching a wall: same onset step and bits with and without the skip", "[contact][skip]") {
  const double dt = 1e-4, v0 = 0.5;            // 50 um per step
  const double gap = (40.5) * v0 * dt;          // onset at step 41: v n dt > gap first for n = 41
  auto make = [&](bool skip) {
    integrate::System sys;
    sys.environment.gravity = Vec3::Zero();
    add_body(sys, posed_box(Vec3(0.2, 0.15, 0.15), Vec3(-0.2 - gap, 0.02, -0.01)), 930.0, Motion::free,
             Vec3(v0, 0, 0));
    add_body(sys, posed_box(Vec3(0.25, 1, 1), Vec3(0.25, 0, 0)), 930.0, Motion::fixed);
    return start(std::move(sys), skip, dt);
  };
  Run on = make(true), off = make(false);
  const auto [onset, skipped] = step_together(on, off, 120);
  INFO("onset step " << onset << ", skipped pair-steps " << skipped);
  CHECK(onset == 41);
  CHECK(skipped > 20);  // the pair skipped most of the approach (the gap halves at each new certificate)
}

TEST_CASE("a spinning plank reaching a box by rotation: same bits with and without the skip", "[contact][skip]") {
  // Plank 1.0 x 0.1 x 0.1 about its centre at the origin, spinning about z at 2 rad/s (end speed ~1 m/s), and
  // a fixed box 0.27 m away along y: the plank's long face reaches the box's corner after ~72 degrees (~6300
  // steps), by rotation only (the plank's centre does not move).
  const double dt = 1e-4, w = 2.0;
  auto make = [&](bool skip) {
    integrate::System sys;
    sys.environment.gravity = Vec3::Zero();
    add_body(sys, posed_box(Vec3(0.5, 0.05, 0.05), Vec3::Zero()), 930.0, Motion::free, Vec3::Zero(),
             Vec3(0, 0, w));
    // Box |x| < 0.05, 0.32 < y < 0.52: inside the circle the plank's ends sweep (radius ~0.5).
    add_body(sys, posed_box(Vec3(0.05, 0.1, 0.05), Vec3(0.0, 0.42, 0.0)), 930.0, Motion::fixed);
    return start(std::move(sys), skip, dt);
  };
  Run on = make(true), off = make(false);
  const auto [onset, skipped] = step_together(on, off, 9000);  // a quarter turn takes ~7850 steps
  INFO("onset step " << onset << ", skipped pair-steps " << skipped);
  CHECK(onset > 0);
  CHECK(skipped > 100);
}

TEST_CASE("the 512-cell Voronoi box: 300 steps with the same bits with and without the skip", "[contact][skip]") {
  const std::string obj = std::string(RIDGEDEM_DATA_DIR) + "/voronoi-box-512.obj";
  const auto bodies = geometry::import_obj_file(obj);
  auto make = [&](bool skip) {
    auto p = voronoi_box_params();
    p.skin = 2e-4;  // a fiftieth of the benchmark's: broad-phase rebuilds within the 300 steps (certificates carried)
    p.skip_apart = skip;
    auto vb = make_voronoi_box(bodies, p);
    Run r;
    r.cm = vb.contact;
    r.sim = std::make_unique<integrate::Simulation>(std::move(vb.sys), sim_params(1e-4));
    return r;
  };
  Run on = make(true), off = make(false);
  const auto [onset, skipped] = step_together(on, off, 300);
  INFO("onset step " << onset << ", skipped pair-steps " << skipped << ", rebuilds "
                     << on.cm->broad_phase().rebuilds());
  CHECK(onset == 1);
  CHECK(skipped > 1000);
  CHECK(on.cm->broad_phase().rebuilds() > 1);
}
