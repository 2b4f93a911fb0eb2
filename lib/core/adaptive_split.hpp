// ridgedem/core/adaptive_split.hpp — cuts of a per-particle loop's free particles among the threads, moved toward
// equal measured time: for the loops whose cost per particle differs by kind of particle in ways the integrator's
// even split (core/particle_owners.hpp) does not see. On the lab S1 scene in its second phase the drag's thread that
// owns the rubble (every face wet) worked 1.8x the other's time, and buoyancy's thread that owns the intact sheet
// (every cell cut by the waterline, rubble mostly submerged whole) 1.7x the other's.
//
// How: thread t runs items [c_t, c_{t+1}) of the owners' free list (the same list and order, so a particle's lines
// stay with its owner except near a cut) and times itself. Every kCalls calls the cuts move kRelax (3/4) of the way
// toward the cuts that would have equalised the summed times, taking each run's cost as uniform over its items; a
// move is at most an eighth of the list (a thread descheduled on a shared machine must not swing the cuts). The
// owners' other (prescribed) runs are taken as they are. Scheduling only: each particle is computed on its own, so
// results never depend on the cuts (rung ridging test_thread_blocks runs the loops under any split).
#pragma once
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/particle_owners.hpp"
#include "core/thread_blocks.hpp"

namespace ridgedem {

class AdaptiveSplit {
 public:
  static constexpr int kCalls = 16;        ///< calls whose times are summed before the cuts move
  static constexpr double kRelax = 0.75;  ///< fraction of the way to the estimated cuts moved per window

  /// The cuts for these owners: reset to the owners' own free runs when the owners changed (generation, team).
  void follow(const ParticleOwners& owners) { follow(owners.free_runs(), owners.generation(), 2); }
  /// Reset to `initial` (cuts multiples of `align`) when `key` changed or the team or item count did.
  void follow(const ThreadBlocks& initial, std::uint64_t key, std::size_t align) {
    if (key == generation_ && runs_.threads() == initial.threads() && runs_.size() == initial.size()) return;
    generation_ = key;
    align_ = std::max<std::size_t>(align, 1);
    runs_ = initial;
    seconds_.assign(static_cast<std::size_t>(std::max(initial.threads(), 1)) * kStride, 0.0);
    cost_.assign(static_cast<std::size_t>(std::max(initial.threads(), 1)), 0.0);
    next_.reserve(initial.bounds().size());
    calls_ = 0;
  }
  const ThreadBlocks& runs() const { return runs_; }
  /// Thread t's time in the call now ending (written by thread t only; a cache line per thread).
  double& seconds(int t) { return seconds_[static_cast<std::size_t>(t) * kStride]; }

  /// After a call: sums, and every kCalls calls moves the cuts.
  void adapt() {
    if (++calls_ < kCalls) return;
    calls_ = 0;
    const int nt = runs_.threads();
    const std::size_t m = runs_.size();
    if (nt < 2 || m == 0) return;
    // Cumulative cost at each cut, each run's cost spread evenly over its items. Into scratch sized by follow(): no
    // allocation in the step loop.
    double total = 0.0;
    for (int t = 0; t < nt; ++t) {
      cost_[t] = std::max(seconds(t), 0.0);
      total += cost_[t];
      seconds(t) = 0.0;
    }
    if (!(total > 0.0) || !std::isfinite(total)) return;
    const std::vector<std::size_t>& bounds = runs_.bounds();
    next_.assign(bounds.begin(), bounds.end());
    int run = 0;
    double before = 0.0;  // cost of the runs before `run`
    for (int t = 1; t < nt; ++t) {
      const double target = total * t / nt;
      while (run < nt - 1 && before + cost_[run] < target) before += cost_[run++];
      const std::size_t b0 = bounds[run], b1 = bounds[run + 1];
      const double frac = cost_[run] > 0.0 ? (target - before) / cost_[run] : 0.5;
      const double ideal = static_cast<double>(b0) + std::clamp(frac, 0.0, 1.0) * static_cast<double>(b1 - b0);
      const double limit = static_cast<double>(m) / 8.0;
      const double step = std::clamp(kRelax * (ideal - static_cast<double>(bounds[t])), -limit, limit);
      std::size_t c = static_cast<std::size_t>(std::llround(static_cast<double>(bounds[t]) + step));
      c = std::min(m, (c + align_ - 1) / align_ * align_);  // as the initial runs (owners: even, the update's pairs)
      next_[t] = std::max(c, next_[t - 1]);
    }
    next_[static_cast<std::size_t>(nt)] = m;
    runs_.swap_bounds(next_);  // next_ keeps the old buffer for the next window
  }

 private:
  static constexpr std::size_t kStride = 8;  ///< doubles between two threads' times (64 bytes)
  std::uint64_t generation_ = ~std::uint64_t{0};
  std::size_t align_ = 2;
  ThreadBlocks runs_;
  std::vector<double> seconds_;
  std::vector<double> cost_;       ///< scratch of adapt(): each run's summed time
  std::vector<std::size_t> next_;  ///< scratch of adapt(): the new bounds
  int calls_ = 0;
};

/// for_each_owned (core/particle_owners.hpp) with the free particles cut by `split` (followed to `owners` first),
/// each thread timing its share; the other particles by the owners' runs. Falls back to for_each_owned's own
/// paths when the owners do not fit n particles and the team. f must not throw.
template <class F>
void for_each_adaptive(const ParticleOwners* owners, AdaptiveSplit& split, std::size_t n, std::size_t min_parallel,
                       F&& f) {
  if (n < min_parallel || omp_get_max_threads() == 1 || !owners || !owners->fits(n, omp_get_max_threads())) {
    for_each_owned(owners, n, min_parallel, f);
    return;
  }
  split.follow(*owners);
  const ThreadBlocks& runs = split.runs();
#pragma omp parallel
  {
    const int t = omp_get_thread_num();
    if (omp_get_num_threads() == runs.threads()) {
      const double t0 = omp_get_wtime();
      const auto& fr = owners->free_ids();
      for (std::size_t k = runs.begin(t); k < runs.end(t); ++k) f(static_cast<std::size_t>(fr[k]));
      const auto& ot = owners->other_ids();
      for (std::size_t k = owners->other_runs().begin(t); k < owners->other_runs().end(t); ++k)
        f(static_cast<std::size_t>(ot[k]));
      split.seconds(t) += omp_get_wtime() - t0;
    } else if (t == 0) {  // a smaller team than asked for: one thread does it all
      for (std::size_t i = 0; i < n; ++i) f(i);
    }
  }
  split.adapt();
}

/// for_each_owned over n items (core/thread_blocks.hpp) cut by `split`, which follows `initial` (reset when `key`
/// changes), each thread timing its share. f must not throw.
template <class F>
void for_each_adaptive(const ThreadBlocks& initial, std::uint64_t key, std::size_t align, AdaptiveSplit& split,
                       std::size_t n, std::size_t min_parallel, F&& f) {
  const int nt = omp_get_max_threads();
  if (n < min_parallel || nt == 1 || initial.size() != n || initial.threads() != nt) {
    for_each_owned(&initial, n, min_parallel, f);
    return;
  }
  split.follow(initial, key, align);
  const ThreadBlocks& runs = split.runs();
#pragma omp parallel
  {
    const int t = omp_get_thread_num();
    if (omp_get_num_threads() == runs.threads()) {
      const double t0 = omp_get_wtime();
      for (std::size_t i = runs.begin(t); i < runs.end(t); ++i) f(i);
      split.seconds(t) += omp_get_wtime() - t0;
    } else if (t == 0) {
      for (std::size_t i = 0; i < n; ++i) f(i);
    }
  }
  split.adapt();
}

}  // namespace ridgedem
