// ridgedem/core/particle_owners.hpp — which OpenMP thread owns which particle, the same in every per-particle loop
// of a step (the integrator's update, posing the shapes, gravity, buoyancy, drag, the gathers of beam and contact
// loads, the broad phase's displacement check, the prescribed work), so that a particle's data stay in one core's
// cache from loop to loop.
//
// Why: where two cores share no cache (this project's 2-vCPU machines), a line written by one core and then read
// by the other costs as much as a miss to memory, and a loop that hands particle i to another thread than the loop
// before moves its lines every step (bench/README.md, "Threads and caches": a second loop over the same 4 MB ran
// 1.9× faster on 2 threads when it split like the first, slower than on 1 thread when it was schedule(dynamic)).
//
// The split: the free particles in id order are cut into one contiguous run per thread, and so, separately, are
// the others (kinematic or fixed). Free particles cost most loops' work (integration, hydrostatics, drag, live
// beams), the others only their pose and gathers, so each kind split evenly keeps every loop balanced — a single
// split weighted by kind left the thread owning a kinematic far field posing five times the cells of the other.
// Floe cells are numbered along the floe (geometry::tessellate_floe), so a run of ids is a stretch of floe.
//
// Results do not depend on the owners: each loop computes every particle on its own (no sums across particles in
// a loop), so any split and thread count give the same bits (rung ridging test_thread_blocks).
#pragma once
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/particle_state.hpp"
#include "core/thread_blocks.hpp"

namespace ridgedem {

class ParticleOwners {
 public:
  /// Owners for `threads` threads of the particles of `motion`: free ids and other ids each cut into `threads`
  /// runs of equal length (run starts at even list positions, so the update's pairs stay whole).
  void assign(const std::vector<Motion>& motion, int threads) {
    threads = std::max(threads, 1);
    n_ = motion.size();
    free_.clear();
    other_.clear();
    for (std::size_t i = 0; i < n_; ++i)
      (motion[i] == Motion::free ? free_ : other_).push_back(static_cast<std::int32_t>(i));
    free_runs_.even(free_.size(), threads);
    other_runs_.even(other_.size(), threads);
    ++generation_;
  }
  /// Owners with the free and other runs given (tests: results must not depend on them). Each must cover its list.
  void assign(const std::vector<Motion>& motion, const ThreadBlocks& free_runs, const ThreadBlocks& other_runs) {
    assign(motion, free_runs.threads());
    free_runs_ = free_runs;
    other_runs_ = other_runs;
  }

  int threads() const { return free_runs_.threads(); }
  std::size_t size() const { return n_; }
  /// Changes with every assign (a consumer caches what it derives from the owners by it).
  std::uint64_t generation() const { return generation_; }
  const std::vector<std::int32_t>& free_ids() const { return free_; }
  const std::vector<std::int32_t>& other_ids() const { return other_; }
  const ThreadBlocks& free_runs() const { return free_runs_; }
  const ThreadBlocks& other_runs() const { return other_runs_; }
  /// The owners are for n particles and a team of nt threads.
  bool fits(std::size_t n, int nt) const {
    return n == n_ && nt == threads() && free_runs_.size() == free_.size() && other_runs_.size() == other_.size() &&
           other_runs_.threads() == nt;
  }

 private:
  std::size_t n_ = 0;
  std::vector<std::int32_t> free_, other_;
  ThreadBlocks free_runs_, other_runs_;
  std::uint64_t generation_ = 0;
};

/// The particle count below which the per-particle loops of a step (integrator, posing, buoyancy, drag) run
/// serially: there the thread start-up costs more than the work (and on an oversubscribed machine far more). The
/// cost model of `ridgedem info` books its per-step constant s only at or above it (run/cost_model.cpp).
inline constexpr std::size_t kParallelMinParticles = 256;

/// Calls f(i) for every particle i in [0, n): serially below `min_parallel` particles, else in parallel, thread t
/// taking its free run and then its other run of `owners` (an even split of the ids when `owners` do not fit n
/// particles and the team). f must not throw.
template <class F>
void for_each_owned(const ParticleOwners* owners, std::size_t n, std::size_t min_parallel, F&& f) {
  if (n < min_parallel || omp_get_max_threads() == 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
#pragma omp parallel
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    if (owners && owners->fits(n, nt)) {
      const auto& fr = owners->free_ids();
      for (std::size_t k = owners->free_runs().begin(t); k < owners->free_runs().end(t); ++k)
        f(static_cast<std::size_t>(fr[k]));
      const auto& ot = owners->other_ids();
      for (std::size_t k = owners->other_runs().begin(t); k < owners->other_runs().end(t); ++k)
        f(static_cast<std::size_t>(ot[k]));
    } else {
      for (std::size_t i = ThreadBlocks::even_bound(n, t, nt); i < ThreadBlocks::even_bound(n, t + 1, nt); ++i) f(i);
    }
  }
}

/// max(init, f(0), ..., f(n − 1)) split as in for_each_owned. A maximum does not depend on the order of its
/// operands, so the result is the same for any split. f must not throw.
template <class F>
double max_owned(const ParticleOwners* owners, std::size_t n, std::size_t min_parallel, double init, F&& f) {
  double m = init;
  if (n < min_parallel || omp_get_max_threads() == 1) {
    for (std::size_t i = 0; i < n; ++i) m = std::max(m, f(i));
    return m;
  }
#pragma omp parallel reduction(max : m)
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    if (owners && owners->fits(n, nt)) {
      const auto& fr = owners->free_ids();
      for (std::size_t k = owners->free_runs().begin(t); k < owners->free_runs().end(t); ++k)
        m = std::max(m, f(static_cast<std::size_t>(fr[k])));
      const auto& ot = owners->other_ids();
      for (std::size_t k = owners->other_runs().begin(t); k < owners->other_runs().end(t); ++k)
        m = std::max(m, f(static_cast<std::size_t>(ot[k])));
    } else {
      for (std::size_t i = ThreadBlocks::even_bound(n, t, nt); i < ThreadBlocks::even_bound(n, t + 1, nt); ++i)
        m = std::max(m, f(i));
    }
  }
  return m;
}

}  // namespace ridgedem
