// Rung `ridging` — the per-thread particle blocks (core/thread_blocks.hpp) and the cell order they rely on.
//
// Claims and references:
//  1. ThreadBlocks::balance splits any motion pattern into contiguous blocks that cover [0, n) in order, start at
//     even ids (the paired kernels' pairs stay whole) and carry equal weight up to one alignment step: each block's
//     weight is within 2 × (largest particle weight) of total / T. Reference: the definition (weights free 1,
//     otherwise ThreadBlocks::kOtherWeight). A wrong cut (a skipped threshold, a bound not rounded) breaks one of
//     these for some pattern of the ones tried (all free; a kinematic far field at the front or back of the ids;
//     alternating; fewer particles than threads).
//  2. Results do not depend on the split. The far-field ridging scene of test_far_field (6 m × 2 m floe, kinematic
//     far field, rigid and side floes, water) run 300 steps on 2 threads with the balanced blocks, with blocks
//     skewed to one end (thread 0 owns the first 2 particles only, then the last 2 only), and on 1 thread gives
//     the same positions, orientations and velocities bit for bit. Reference: the 1-thread run (no split at all).
//     A term that summed across particles per thread, or read another thread's particles mid-loop, would differ.
//  3. Cells are numbered along the floe (geometry::tessellate_floe): slabs one d̄ wide in x, each along y. The
//     generators of two cells sharing a face are less than 2 d̄ apart, so their slabs differ by at most 2 and their
//     ids by less than the cells of three consecutive slabs. Reference: that bound counted from the cells' own
//     generators; and the largest id difference is below a tenth of the cell count (about 600 cells, 14 a slab),
//     where Lloyd's random order gives differences of the order of the cell count.
#include <catch2/catch.hpp>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "geometry/floe_tessellation.hpp"
#include "ridging_fixture.hpp"

using namespace ridgedem;

namespace {

double block_weight(const std::vector<Motion>& m, std::size_t lo, std::size_t hi) {
  double w = 0.0;
  for (std::size_t i = lo; i < hi; ++i) w += ThreadBlocks::weight(m[i]);
  return w;
}

scene::RidgingParams scene_params() {
  auto p = verify::small_ridging_params(0.2);
  p.floe_length = 6.0;
  p.floe_width = 2.0;
  p.far_field_kinematic = true;
  return p;
}

struct Snapshot {
  std::vector<Vec3> x, v, omega;
  std::vector<Quat> q;
};

/// 300 steps of the far-field scene on `threads` threads; `skew` < 0: the integrator's blocks; 0: thread 0 owns
/// the first two particles; 1: thread 0 owns all but the last two.
Snapshot run(int threads, int skew) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  const auto r = verify::start_ridging(scene_params(), 0.8);
  integrate::Simulation& sim = *r->sim;
  const std::size_t n = sim.system().state.size();
  if (skew >= 0) {
    ThreadBlocks b;
    b.assign({0, skew == 0 ? std::size_t{2} : (n - 2) / 2 * 2, n});
    sim.set_thread_blocks(b);
  }
  for (int k = 0; k < 300; ++k) sim.step();
  const ParticleState& s = sim.system().state;
  omp_set_num_threads(before);
  return {s.x, s.v, s.omega, s.q};
}

bool same_bits(const Snapshot& a, const Snapshot& b) {
  if (a.x.size() != b.x.size()) return false;
  for (std::size_t i = 0; i < a.x.size(); ++i)
    if (a.x[i] != b.x[i] || a.v[i] != b.v[i] || a.omega[i] != b.omega[i] || a.q[i].coeffs() != b.q[i].coeffs())
      return false;
  return true;
}

}  // namespace

TEST_CASE("thread blocks cover the particles in order, start at even ids and balance the weight", "[ridging][threads]") {
  std::vector<std::vector<Motion>> patterns;
  patterns.emplace_back(2394, Motion::free);
  {
    std::vector<Motion> m(2394, Motion::free);
    std::fill(m.begin(), m.begin() + 1500, Motion::kinematic);  // far field at the low ids
    patterns.push_back(m);
    std::reverse(m.begin(), m.end());  // at the high ids
    patterns.push_back(m);
  }
  {
    std::vector<Motion> m(1001);
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = i % 2 ? Motion::fixed : Motion::free;
    patterns.push_back(m);
  }
  patterns.emplace_back(3, Motion::free);
  for (const auto& m : patterns)
    for (const int T : {1, 2, 3, 8}) {
      ThreadBlocks b;
      b.balance(m, T);
      INFO("n = " << m.size() << ", T = " << T);
      REQUIRE(b.threads() == T);
      REQUIRE(b.begin(0) == 0);
      REQUIRE(b.size() == m.size());
      const double total = block_weight(m, 0, m.size());
      for (int t = 0; t < T; ++t) {
        CHECK(b.begin(t) <= b.end(t));
        if (t > 0) CHECK((b.begin(t) % 2 == 0 || b.begin(t) == m.size()));
        // Each interior bound lies at most two particles (weight ≤ 1 each: the one that crosses the threshold
        // total t / T and the one rounding up to an even id) past its threshold, so a block's weight is within 2 of
        // total / T (plus the round-off of the running sum). Only with fewer particles than 4 a thread can a block
        // fall further short.
        if (m.size() >= 4 * static_cast<std::size_t>(T))
          CHECK(std::abs(block_weight(m, b.begin(t), b.end(t)) - total / T) <= 2.0 + 1e-9 * total);
      }
    }
}

TEST_CASE("a ridging run gives the same bits for any thread blocks and thread count", "[ridging][threads]") {
  const Snapshot one = run(1, -1);
  const Snapshot balanced = run(2, -1);
  const Snapshot low = run(2, 0);
  const Snapshot high = run(2, 1);
  REQUIRE(one.x.size() > 500);
  CHECK(same_bits(one, balanced));
  CHECK(same_bits(one, low));
  CHECK(same_bits(one, high));
}

TEST_CASE("floe cells are numbered slab by slab along x", "[ridging][threads]") {
  geometry::FloeTessellationParams P;
  P.length = 6.0;
  P.width = 2.0;
  P.mean_size = 1.5 * 0.095;
  P.z_bottom = -0.0884;
  P.z_top = 0.0066;
  P.seed = 1;
  const auto t = geometry::tessellate_floe(P);
  const double dbar = P.mean_size;
  std::map<long, int> per_slab;
  std::vector<long> slab(t.cells.size());
  for (std::size_t i = 0; i < t.cells.size(); ++i) {
    slab[i] = std::lround(std::floor(t.cells[i].generator.x() / dbar));
    ++per_slab[slab[i]];
  }
  // Ids are non-decreasing in slab.
  for (std::size_t i = 1; i < t.cells.size(); ++i) CHECK(slab[i] >= slab[i - 1]);
  int worst_excess = -static_cast<int>(t.cells.size()), max_gap = 0;
  for (const auto& f : t.faces) {
    const long s0 = std::min(slab[f.i], slab[f.j]);
    int bound = 0;
    for (long k = s0; k <= s0 + 2; ++k) bound += per_slab.count(k) ? per_slab[k] : 0;
    CHECK(std::abs(slab[f.i] - slab[f.j]) <= 2);
    worst_excess = std::max(worst_excess, std::abs(f.j - f.i) - bound);
    max_gap = std::max(max_gap, std::abs(f.j - f.i));
  }
  CHECK(worst_excess < 0);
  // The cell count per slab is about W / d̄ = 14; the floe has ~600 cells.
  INFO("largest id difference across a face: " << max_gap << " of " << t.cells.size() << " cells");
  CHECK(max_gap * 10 < static_cast<int>(t.cells.size()));
}
