// Rung `ridging` — the per-thread particle owners (core/particle_owners.hpp), the weighted runs of other loops
// (core/thread_blocks.hpp) and the cell order they rely on.
//
// Claims and references:
//  1. ParticleOwners::assign gives each thread one run of the free ids and one of the other ids; the runs cover
//     each list in order, start at even positions (the update's pairs stay whole) and differ in length by at most
//     2 between threads. ThreadBlocks::balance cuts weighted items into runs whose weights are within 2 item
//     weights of total / T. Reference: the definitions. A wrong cut breaks one of these for some pattern of the
//     ones tried (all free; a kinematic far field at the low or the high ids; alternating; fewer than 4 a thread).
//  2. Results do not depend on the owners. The far-field ridging scene of test_far_field (6 m × 2 m floe, kinematic
//     far field, rigid and side floes, water) run 300 steps on 2 threads with the assigned owners, with owners
//     skewed to one thread (thread 0 owns 2 free and 2 other particles, then all but 2 of each), and on 1 thread
//     gives the same positions, orientations and velocities bit for bit. Reference: the 1-thread run (no split).
//     A term that summed across particles per thread, or read another thread's particles mid-loop, would differ.
//  3. Cells are numbered along the floe (geometry::tessellate_floe): slabs one d̄ wide in x, each along y. The
//     generators of two cells sharing a face are less than 2 d̄ apart, so their slabs differ by at most 2 and their
//     ids by less than the cells of three consecutive slabs. Reference: that bound counted from the cells' own
//     generators; and the largest id difference is below a tenth of the cell count (about 600 cells, 14 a slab),
//     where Lloyd's random order gives differences of the order of the cell count.
//  4. The owners only schedule: a free cell fixed by hand between steps (no release, so the owners still list it
//     as free) stays where it is on the next steps, bit for bit, on 2 threads. Reference: a fixed body does not move
//     (MODEL.md §6.1). An update that trusted the owners' lists would integrate it as free.
//  5. AdaptiveSplit (core/adaptive_split.hpp; drag, buoyancy and the beams' loop) moves its cuts to equal time: fed
//     the times of a list of 1000 items whose last 300 cost 5 times the others, its cuts reach the cuts of equal
//     cost (2 threads: item 780; 3: 707 and 853) to within 4 items (two aligned positions) after 12 windows of
//     kCalls calls, never move by more than an eighth of the list in one window, stay multiples of the alignment and
//     cover the list in order; with equal costs they stay where they are. Reference: the cuts computed from the cost
//     profile by hand. A move of the wrong sign, a missing limit or a cut from the wrong run fails one of these.
//     That results do not depend on the cuts is claim 2 (its scene runs those loops on 2 threads, cuts moving).
#include <catch2/catch.hpp>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/adaptive_split.hpp"
#include "geometry/floe_tessellation.hpp"
#include "ridging_fixture.hpp"

using namespace ridgedem;

namespace {


struct Snapshot {
  std::vector<Vec3> x, v, omega;
  std::vector<Quat> q;
};

/// 300 steps of the far-field scene on `threads` threads; `skew` < 0: the integrator's owners; 0: thread 0 owns
/// the first two free and two other particles; 1: all but the last two of each.
Snapshot run(int threads, int skew) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  const auto r = verify::start_ridging(verify::far_field_ridging_params(), 0.8);
  integrate::Simulation& sim = *r->sim;
  if (skew >= 0) {
    ParticleOwners o = sim.owners();
    const auto cut = [&](std::size_t m) {
      ThreadBlocks b;
      b.assign({0, skew == 0 ? std::size_t{2} : (m - 2) / 2 * 2, m});
      return b;
    };
    ParticleOwners skewed;
    skewed.assign(sim.system().state.motion, cut(o.free_ids().size()), cut(o.other_ids().size()));
    sim.set_owners(skewed);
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

TEST_CASE("owners and weighted runs cover the items in order, start at even positions and balance",
          "[ridging][threads]") {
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
  const auto check_runs = [](const ThreadBlocks& b, std::size_t m, int T, bool even_lengths) {
    REQUIRE(b.threads() == T);
    REQUIRE(b.begin(0) == 0);
    REQUIRE(b.size() == m);
    std::size_t lo = m, hi = 0;
    for (int t = 0; t < T; ++t) {
      CHECK(b.begin(t) <= b.end(t));
      if (t > 0) CHECK((b.begin(t) % 2 == 0 || b.begin(t) == m));
      lo = std::min(lo, b.end(t) - b.begin(t));
      hi = std::max(hi, b.end(t) - b.begin(t));
    }
    if (even_lengths && m >= 4 * static_cast<std::size_t>(T)) CHECK(hi - lo <= 2);
  };
  for (const auto& m : patterns)
    for (const int T : {1, 2, 3, 8}) {
      INFO("n = " << m.size() << ", T = " << T);
      ParticleOwners o;
      o.assign(m, T);
      REQUIRE(o.fits(m.size(), T));
      REQUIRE(o.free_ids().size() + o.other_ids().size() == m.size());
      for (const auto i : o.free_ids()) CHECK(m[i] == Motion::free);
      for (const auto i : o.other_ids()) CHECK(m[i] != Motion::free);
      CHECK(std::is_sorted(o.free_ids().begin(), o.free_ids().end()));
      CHECK(std::is_sorted(o.other_ids().begin(), o.other_ids().end()));
      check_runs(o.free_runs(), o.free_ids().size(), T, true);
      check_runs(o.other_runs(), o.other_ids().size(), T, true);
      // Weighted runs: the free cells weigh 1, the others 0.15.
      ThreadBlocks w;
      const auto weight = [&](std::size_t i) { return m[i] == Motion::free ? 1.0 : 0.15; };
      w.balance(m.size(), T, 2, weight);
      check_runs(w, m.size(), T, false);
      double total = 0.0;
      for (std::size_t i = 0; i < m.size(); ++i) total += weight(i);
      // Each interior bound lies at most two items (weight ≤ 1 each: the one that crosses the threshold total t / T
      // and the one rounding up to an even index) past its threshold, so a run's weight is within 2 of total / T
      // (plus the round-off of the running sum); with fewer than 4 items a thread a run can fall further short.
      if (m.size() >= 4 * static_cast<std::size_t>(T))
        for (int t = 0; t < T; ++t) {
          double wt = 0.0;
          for (std::size_t i = w.begin(t); i < w.end(t); ++i) wt += weight(i);
          CHECK(std::abs(wt - total / T) <= 2.0 + 1e-9 * total);
        }
    }
}

TEST_CASE("adaptive cuts reach equal time, within the move limit and the alignment", "[ridging][threads]") {
  const std::size_t m = 1000;
  const auto cost = [](std::size_t i) { return i < 700 ? 1.0 : 5.0; };
  for (const int T : {2, 3}) {
    for (const bool uneven : {true, false}) {
      INFO("T = " << T << (uneven ? ", last 300 items 5x" : ", equal costs"));
      ThreadBlocks even;
      even.even(m, T, 2);
      AdaptiveSplit split;
      split.follow(even, 1, 2);
      std::vector<std::size_t> prev = split.runs().bounds();
      for (int w = 0; w < 12; ++w) {
        for (int c = 0; c < AdaptiveSplit::kCalls; ++c) {
          for (int t = 0; t < T; ++t) {
            double sec = 0.0;
            for (std::size_t i = split.runs().begin(t); i < split.runs().end(t); ++i) sec += uneven ? cost(i) : 1.0;
            split.seconds(t) += 1e-6 * sec;
          }
          split.adapt();
        }
        const auto& b = split.runs().bounds();
        REQUIRE(b.size() == static_cast<std::size_t>(T) + 1);
        CHECK(b.front() == 0);
        CHECK(b.back() == m);
        for (int t = 1; t <= T; ++t) {
          CHECK(b[t - 1] <= b[t]);
          CHECK(b[t] % 2 == 0);
          CHECK(std::abs(static_cast<double>(b[t]) - static_cast<double>(prev[t])) <= m / 8.0 + 2.0);
        }
        prev = b;
      }
      // Equal cost: total 700 + 5 * 300 = 2200; T = 2: 1100 at 700 + 400 / 5 = 780; T = 3: 733.3 at
      // 700 + 33.3 / 5 = 706.7, 1466.7 at 700 + 766.7 / 5 = 853.3. (A cut whose run straddles the change of cost
      // converges slowest: the estimate spreads a run's time evenly over its items.)
      const std::vector<double> want =
          !uneven ? std::vector<double>{even.begin(1) * 1.0, T == 3 ? even.begin(2) * 1.0 : 0.0}
                  : (T == 2 ? std::vector<double>{780.0} : std::vector<double>{706.7, 853.3});
      for (int t = 1; t < T; ++t) CHECK(std::abs(static_cast<double>(split.runs().begin(t)) - want[t - 1]) <= 4.0);
    }
  }
}

TEST_CASE("a ridging run gives the same bits for any owners and thread count", "[ridging][threads]") {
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

TEST_CASE("a motion changed by hand is honoured although the owners still list the old one", "[ridging][threads]") {
  const int before = omp_get_max_threads();
  omp_set_num_threads(2);
  const auto r = verify::start_ridging(verify::far_field_ridging_params(), 0.8);
  integrate::Simulation& sim = *r->sim;
  for (int k = 0; k < 10; ++k) sim.step();
  ParticleState& s = sim.system().state;
  REQUIRE(!sim.owners().free_ids().empty());
  const std::size_t i = static_cast<std::size_t>(sim.owners().free_ids()[sim.owners().free_ids().size() / 2]);
  REQUIRE(s.is_free(i));
  s.motion[i] = Motion::fixed;
  const Vec3 x = s.x[i];
  const Quat q = s.q[i];
  for (int k = 0; k < 20; ++k) sim.step();
  CHECK(s.x[i] == x);
  CHECK(s.q[i].coeffs() == q.coeffs());
  omp_set_num_threads(before);
}
