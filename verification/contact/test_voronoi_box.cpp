// needs: overlap integrate
// Rung `contact` — the 512-cell Voronoi box (the benchmark scene, bench/data/README.md) runs stably.
//
// Claim: 1000 steps (0.1 s; 2000+ in bench/bench_contact; kept at 1000 so the test stays < 60 s on a loaded
// 2-core machine: ~90 % of the time is the narrow phase) of the undamped volume_linear pile in six fixed walls at dt = 1e-4 s stay
// stable: the instability guard (finite state; H = stored + dissipated not growing by > 5 % of the energy in
// motion over 10 checks) never fires, every centroid stays inside the box, no overlap exceeds 2 % of a cell
// volume (initial overlaps ~0.1 %; gravity compresses the pile by ~rho g H / k_V ~ 3e-4 of a cell size per
// layer), and the pile stays compact: kinetic energy < 10 % of m g H (H = box height) — a blow-up or
// explosion gives O(1) or more. Also (first 50 steps): two runs with 2 threads are bit-identical, and 1 vs 2
// threads agree to round-off (1e-12 m; the gather order is fixed per particle, so normally bit-identical). The
// runs are built from ONE import of the OBJ file; the import was not reproducible bit for bit between calls
// (CGAL's hull order), which was the cause of the intermittent same-thread-count difference; it now is
// (obj_import.cpp, asserted in test_obj_import), and the single import keeps this test about contact alone.
// The same scene for 5000 steps: test_voronoi_box_long.cpp (label long).
#include <catch2/catch.hpp>
#include <omp.h>

#include "voronoi_box_scene.hpp"

using namespace ridgedem;
using namespace ridgedem::verify;

namespace {
const std::string kObj = std::string(RIDGEDEM_DATA_DIR) + "/voronoi-box-512.obj";
}

TEST_CASE("voronoi box of 512 cells runs stably for 1000 steps", "[contact][voronoi]") {
  auto vb = make_voronoi_box(kObj, voronoi_box_params());
  const Vec3 lo = vb.lo, hi = vb.hi;
  auto* cm = vb.contact;
  const std::size_t n = vb.cells;
  integrate::Simulation sim(std::move(vb.sys), sim_params(1e-4));
  const auto [mass, vmin] = pile_scales(sim.system().state, n);
  std::size_t carrying = 0;
  for (int k = 0; k < 1000; ++k) {
    sim.step();
    carrying = std::max(carrying, cm->carrying_contacts());
  }
  REQUIRE_NOTHROW(sim.check());
  const auto& s = sim.system().state;
  for (std::size_t i = 0; i < n; ++i) {
    REQUIRE((s.x[i].array() > lo.array()).all());
    REQUIRE((s.x[i].array() < hi.array()).all());
  }
  double vmax = 0;
  for (const auto& c : cm->history().records()) vmax = std::max(vmax, c.volume);
  const auto L = sim.ledger();
  INFO("carrying contacts " << carrying << ", max overlap / smallest cell " << vmax / vmin << ", kinetic "
                            << L.kinetic << " J, m g H " << mass * 9.81 * (hi.z() - lo.z()) << " J");
  CHECK(carrying > 5 * n / 2);
  CHECK(vmax < 0.02 * vmin);
  CHECK(L.kinetic < 0.1 * mass * 9.81 * (hi.z() - lo.z()));
}

TEST_CASE("same thread count is bit-identical; 1 and 2 threads agree to round-off", "[contact][voronoi][determinism]") {
  std::vector<Vec3> x[3];
  const int threads[3] = {2, 2, 1};
  // Imported once (see the header): the runs differ only in their thread count.
  const auto cells = geometry::import_obj_file(kObj);
  for (int t = 0; t < 3; ++t) {
    omp_set_num_threads(threads[t]);
    auto vb = make_voronoi_box(cells, voronoi_box_params());
    integrate::Simulation sim(std::move(vb.sys), sim_params(1e-4));
    for (int k = 0; k < 50; ++k) sim.step();
    x[t] = sim.system().state.x;
  }
  omp_set_num_threads(2);
  REQUIRE(x[0].size() == x[1].size());
  std::size_t bit_diff = 0;
  double max_diff = 0;
  for (std::size_t i = 0; i < x[0].size(); ++i) {
    REQUIRE((x[0][i].array() == x[1][i].array()).all());
    bit_diff += (x[0][i].array() != x[2][i].array()).any() ? 1 : 0;
    max_diff = std::max(max_diff, (x[0][i] - x[2][i]).norm());
  }
  // 1 vs 2 threads: the per-particle gather order is fixed, so they are bit-identical too (the intermittent
  // last-bit difference seen before came from re-importing the OBJ per run); the issue asks for round-off
  // agreement, asserted as 1e-12 m on coordinates of ~1 m after 50 steps, and the count is reported.
  INFO("bodies differing in the last bits (1 vs 2 threads): " << bit_diff << ", max |dx| = " << max_diff);
  CHECK(max_diff <= 1e-12);
}
