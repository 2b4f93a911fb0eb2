// Rung `ridging` — a small end-to-end ridging run.
//
// Claim: with the whole force pipeline (beams with damping, failure and softening; contacts; buoyancy; drag;
// gravity) a deformable floe pushed against the rigid floe of paper §2.2 behaves as a ridging run must:
//   (1) the ridging force F (x-force on the rigid floe) starts at zero and rises once the floes meet;
//   (2) beams break (the floe fails);
//   (3) rubble goes under the rigid floe (an ice particle lies wholly below the rigid floe's bottom, behind its
//       bottom front corner);
//   (4) the keel deepens: D grows from the level-ice draft (0.93 h) by more than h;
//   (5) the energy ledger closes: initial energy + work in = stored + dissipated, within 3 % of the work in.
// Reference: the paper's qualitative description (§3.1) and energy conservation. Tolerance (5): the ledger books
// dissipation at first order in dt (beam damping at the lagged velocities) and the contact elastic energy at the
// step; over ~10^4 steps with dt at half the stability estimate the measured mismatch is well below 3 % — an
// unbooked dissipation channel (e.g. drag or plasticity) would be tens of per cent of the work in.
// Speed: pushed at 0.2 m/s (4× the paper's speed) over 1.0 m so that it runs in well under a minute.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "ridging_fixture.hpp"

using namespace ridgedem;

TEST_CASE("small ridging run: force rises, beams break, rubble goes under, keel deepens, ledger closes",
          "[ridging]") {
  const auto p = verify::small_ridging_params(0.2);
  const auto run = verify::start_ridging(p, 0.5);
  scene::RidgingScene& rs = run->rs;
  integrate::Simulation& sim = *run->sim;
  const scene::RidgeProbe& probe = *run->probe;

  const EnergyLedger e0 = sim.ledger();
  const double total0 = e0.stored() + e0.dissipated() - e0.work_in;
  const auto prof0 = probe.profile(sim.system().state, *sim.system().shapes, sim.time());
  double f_first = probe.ridging_force(sim.system().state), f_max = 0.0;
  const double t_end = 1.0 / p.velocity;
  std::int64_t n = 0;
  while (sim.time() < t_end - 0.5 * sim.dt()) {
    sim.step();
    f_max = std::max(f_max, probe.ridging_force(sim.system().state));
    ++n;
  }
  sim.check();
  const auto& st = sim.system().state;
  const auto prof1 = probe.profile(st, *sim.system().shapes, sim.time());
  std::size_t broken = 0;
  for (std::size_t b = 0; b < rs.beams->size(); ++b) broken += rs.beams->state(b) == bonds::BondState::broken;
  int under = 0;
  for (std::int32_t id : rs.floe) {
    const auto& bb = sim.system().shapes->aabb[id];
    if (bb.hi.z() < rs.rigid_bottom && bb.lo.x() > rs.rigid_bottom_front_x) ++under;
  }
  const EnergyLedger e1 = sim.ledger();
  const double mismatch = e1.stored() + e1.dissipated() - e1.work_in - total0;
  std::printf("ridging smoke: %zu particles, %zu beams, dt %.3e s, %lld steps; F0 %.3g N, Fmax %.3g N; broken %zu; "
              "under %d; D %.4f -> %.4f m; work in %.4g J, mismatch %.3g J (%.3g %%)\n",
              st.size(), rs.beams->size(), sim.dt(), static_cast<long long>(n), f_first, f_max, broken, under,
              prof0.D, prof1.D, e1.work_in, mismatch, 100 * mismatch / e1.work_in);
  CHECK(std::abs(f_first) == 0.0);
  CHECK(f_max > 0.0);
  CHECK(broken > 0);
  CHECK(under > 0);
  CHECK(prof1.D > prof0.D + p.h);
  REQUIRE(e1.work_in > 0.0);
  CHECK(std::abs(mismatch) < 0.03 * e1.work_in);
}
