// needs: overlap integrate
// Rung `contact`, label `long` (not in CI) — the 512-cell Voronoi box runs stably for thousands of steps.
//
// Claim: the benchmark scene of bench/data/README.md (undamped volume_linear pile in six fixed walls,
// dt = 1e-4 s) runs 5000 steps (0.5 s) stably: the instability guard (finite state; H = stored + dissipated not
// growing without a source) never fires, every centroid stays in the box, no overlap exceeds 2 % of the
// smallest cell volume, and the pile stays compact (kinetic energy < 10 % of m g H). Same checks and reasons as
// test_voronoi_box.cpp (the 1000-step rung in CI); a late blow-up — the failure mode of an undamped pile whose
// contact stiffness or time step is wrong — shows only after many steps, hence this longer run. Also: the
// kinetic energy of the last 1000 steps does not exceed that of the first 1000 by more than 2× (no slow energy
// pumping; an undamped pile with a drift-free integrator keeps a bounded, fluctuating kinetic energy).
#include <catch2/catch.hpp>

#include "voronoi_box_scene.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

TEST_CASE("voronoi box of 512 cells runs stably for 5000 steps", "[contact][voronoi][long]") {
  auto vb = make_voronoi_box(std::string(RIDGEDEM_DATA_DIR) + "/voronoi-box-512.obj", voronoi_box_params());
  const Vec3 lo = vb.lo, hi = vb.hi;
  auto* cm = vb.contact;
  const std::size_t n = vb.cells;
  integrate::Simulation sim(std::move(vb.sys), sim_params(1e-4));
  const auto [mass, vmin] = pile_scales(sim.system().state, n);
  double ke_first = 0.0, ke_last = 0.0, vmax = 0.0;
  std::size_t carrying = 0;
  for (int k = 0; k < 5000; ++k) {
    sim.step();
    carrying = std::max(carrying, cm->carrying_contacts());
    const double ke = sim.ledger().kinetic;
    if (k < 1000) ke_first = std::max(ke_first, ke);
    if (k >= 4000) ke_last = std::max(ke_last, ke);
    if (k % 500 == 499)
      for (const auto& c : cm->history().records()) vmax = std::max(vmax, c.volume);
  }
  REQUIRE_NOTHROW(sim.check());
  const auto& s = sim.system().state;
  for (std::size_t i = 0; i < n; ++i) {
    REQUIRE((s.x[i].array() > lo.array()).all());
    REQUIRE((s.x[i].array() < hi.array()).all());
  }
  const double mgh = mass * 9.81 * (hi.z() - lo.z());
  INFO("carrying contacts " << carrying << ", max overlap / smallest cell " << vmax / vmin << ", max kinetic first "
                            << ke_first << " J, last " << ke_last << " J, m g H " << mgh << " J");
  CHECK(carrying > 5 * n / 2);
  CHECK(vmax < 0.02 * vmin);
  CHECK(ke_last < 0.1 * mgh);
  CHECK(ke_last < 2.0 * ke_first);
}
