// bench/bench_overlap.cpp — cost of the contact narrow phase (geometry::overlap) and of the buoyancy clip.
//
// Cases, ns per pair, single thread:
//   FloePrismTouching — two hexagon-like floe prisms (circumradius 1 m, h = 1 m, z in [−0.93, 0.07] m) sharing a
//     vertical face, pushed together by 1e-4 m, coplanar tops and bottoms, under a common random rotation
//     (64 such pairs cycled, so branch prediction sees realistic variety);
//   RubbleOverlapping — random convex hulls of 12 points (20 triangles, semi-axes 0.5/0.35/0.25 m), random
//     rotations, centres 0.15–0.45 m apart (overlapping);
//   SeparatedNoHint / SeparatedWithHint — rubble pairs whose AABBs overlap but which are separated, without
//     and with the temporal-coherence hint filled by a previous call;
//   ClipPrism — clip_by_plane of a rotated floe prism at the water line (buoyancy + wetted faces).
// Counter min_ns: the fastest pass over all pairs of a case, ns per pair (the machine is shared; see BestPass).
// Run: build/<dir>/bench/bench_overlap --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <vector>

#include "../verification/geometry/random_polyhedra.hpp"
#include "geometry/overlap.hpp"
#include "geometry/plane_clip.hpp"

using namespace ridgedem;
using namespace ridgedem::geometry;

namespace {

struct Pair {
  ConvexPolyhedron a, b;
  OverlapHint hint;
};

std::vector<Pair> floe_pairs() {
  Rng rng(11);
  std::vector<Pair> v;
  while (v.size() < 64) {
    const auto poly = testing::floe_polygon(rng, 1.0, 0.1);
    const auto a = ConvexPolyhedron::prism(poly, -0.93, 0.07);
    const auto b = testing::translated(ConvexPolyhedron::prism(testing::mirror_polygon(poly), -0.93, 0.07),
                                       Vec3(-1e-4, 0, 0));
    const Pose pose{Vec3(rng.uniform(-50, 50), rng.uniform(-5, 5), 0.0), testing::random_rotation(rng)};
    v.push_back({a.transformed(pose), b.transformed(pose), {}});
  }
  return v;
}

std::vector<Pair> rubble_pairs(bool separated) {
  Rng rng(12);
  std::vector<Pair> v;
  const Vec3 axes(0.5, 0.35, 0.25);
  while (v.size() < 64) {
    const auto a = testing::random_rubble(rng, 12, axes), b = testing::random_rubble(rng, 12, axes);
    const Vec3 x0(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-1, 1));
    Vec3 dir(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    dir.normalize();
    const double dist = separated ? rng.uniform(0.5, 1.0) : rng.uniform(0.15, 0.45);
    Pair p{a.transformed(Pose{x0, testing::random_rotation(rng)}),
           b.transformed(Pose{x0 + dist * dir, testing::random_rotation(rng)}), {}};
    Overlap o;
    const bool hit = overlap(p.a, p.b, o);
    if (separated == hit) continue;
    if (separated && !p.a.aabb().overlaps(p.b.aabb())) continue;  // broad phase would have dropped it
    v.push_back(p);
  }
  return v;
}

// The machine is shared: besides Google Benchmark's averages, report `min_ns`, the fastest pass over the
// whole set of pairs (ns per pair), which approximates the cost on an unloaded core (a pass takes tens of µs,
// far below a scheduler time slice, so some passes run uninterrupted).
class BestPass {
 public:
  explicit BestPass(std::size_t n) : n_(n), t0_(Clock::now()) {}
  void tick(std::size_t k) {
    if (k != 0) return;
    const auto t1 = Clock::now();
    if (started_) best_ = std::min(best_, std::chrono::duration<double, std::nano>(t1 - t0_).count() / n_);
    started_ = true;
    t0_ = t1;
  }
  void report(benchmark::State& state) const { state.counters["min_ns"] = best_; }

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t n_;
  Clock::time_point t0_;
  bool started_ = false;
  double best_ = std::numeric_limits<double>::infinity();
};

void run_pairs(benchmark::State& state, std::vector<Pair>& pairs, bool use_hint) {
  std::size_t k = 0;
  Overlap o;
  BestPass best(pairs.size());
  for (auto _ : state) {
    Pair& p = pairs[k];
    benchmark::DoNotOptimize(overlap(p.a, p.b, o, use_hint ? &p.hint : nullptr));
    benchmark::DoNotOptimize(o);
    if (++k == pairs.size()) k = 0;
    best.tick(k);
  }
  best.report(state);
  state.SetItemsProcessed(state.iterations());
}

void FloePrismTouching(benchmark::State& state) {
  auto pairs = floe_pairs();
  run_pairs(state, pairs, true);
}
void RubbleOverlapping(benchmark::State& state) {
  auto pairs = rubble_pairs(false);
  run_pairs(state, pairs, true);
}
void SeparatedNoHint(benchmark::State& state) {
  auto pairs = rubble_pairs(true);
  run_pairs(state, pairs, false);
}
void SeparatedWithHint(benchmark::State& state) {
  auto pairs = rubble_pairs(true);
  Overlap o;
  for (auto& p : pairs) overlap(p.a, p.b, o, &p.hint);
  run_pairs(state, pairs, true);
}
void ClipPrism(benchmark::State& state) {
  Rng rng(13);
  std::vector<ConvexPolyhedron> prisms;
  for (int k = 0; k < 64; ++k) {
    const auto a = ConvexPolyhedron::prism(testing::floe_polygon(rng, 1.0, 0.1), -0.93, 0.07);
    const Quat q = Quat(Eigen::AngleAxisd(0.2, Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), 0).normalized()));
    prisms.push_back(a.transformed(Pose{Vec3(rng.uniform(-50, 50), rng.uniform(-5, 5), 0.0), q}));
  }
  std::size_t k = 0;
  PlaneClip c;
  BestPass best(prisms.size());
  for (auto _ : state) {
    clip_by_plane(prisms[k], Vec3::UnitZ(), 0.0, c);
    benchmark::DoNotOptimize(c);
    if (++k == prisms.size()) k = 0;
    best.tick(k);
  }
  best.report(state);
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(FloePrismTouching);
BENCHMARK(RubbleOverlapping);
BENCHMARK(SeparatedNoHint);
BENCHMARK(SeparatedWithHint);
BENCHMARK(ClipPrism);
BENCHMARK_MAIN();
