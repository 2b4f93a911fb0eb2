// ridgedem/core/thread_blocks.hpp — contiguous runs of items, one per OpenMP thread, for loops whose items are
// not particles (beam pairs, contact records): each thread takes the same run step after step, so an item's lines
// stay in one core's cache (core/particle_owners.hpp says why that matters and does the same for particles).
// Runs are cut evenly or by a weight per item; results never depend on them (each item is computed on its own).
#pragma once
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>


namespace ridgedem {

class ThreadBlocks {
 public:
  /// Blocks for `threads` threads over n items of weight w(i) ≥ 0: bound t is the first multiple of `align` after
  /// the item at which the running weight reaches total t / threads.
  template <class W>
  void balance(std::size_t n, int threads, std::size_t align, W&& w) {
    threads = std::max(threads, 1);
    align = std::max<std::size_t>(align, 1);
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) total += w(i);
    bounds_.assign(static_cast<std::size_t>(threads) + 1, n);
    bounds_[0] = 0;
    int t = 1;
    double acc = 0.0;
    for (std::size_t i = 0; i < n && t < threads; ++i) {
      acc += w(i);
      while (t < threads && acc >= total * t / threads) {
        const std::size_t b = std::min(n, ((i + 1 + align - 1) / align) * align);
        bounds_[t] = std::max(b, bounds_[t - 1]);
        ++t;
      }
    }
  }

  /// Even blocks of `n` items for `threads` threads, boundaries multiples of `align`.
  void even(std::size_t n, int threads, std::size_t align = 2) {
    threads = std::max(threads, 1);
    bounds_.assign(static_cast<std::size_t>(threads) + 1, n);
    for (int t = 0; t < threads; ++t) bounds_[t] = even_bound(n, t, threads, align);
  }

  /// Start of block t of `threads` even blocks of n items: n t / threads rounded up to a multiple of `align`.
  static std::size_t even_bound(std::size_t n, int t, int threads, std::size_t align = 2) {
    if (t >= threads) return n;
    return std::min(n, (n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads) + align - 1) / align *
                           align);
  }

  /// Given bounds (threads + 1 non-decreasing entries from 0 to the item count).
  void assign(std::vector<std::size_t> bounds) { bounds_ = std::move(bounds); }
  /// Given bounds as assign(), exchanging buffers with `bounds` (which gets the old ones): no allocation.
  void swap_bounds(std::vector<std::size_t>& bounds) { bounds_.swap(bounds); }

  int threads() const { return bounds_.empty() ? 0 : static_cast<int>(bounds_.size()) - 1; }
  std::size_t size() const { return bounds_.empty() ? 0 : bounds_.back(); }
  std::size_t begin(int t) const { return bounds_[static_cast<std::size_t>(t)]; }
  std::size_t end(int t) const { return bounds_[static_cast<std::size_t>(t) + 1]; }
  const std::vector<std::size_t>& bounds() const { return bounds_; }
  bool operator==(const ThreadBlocks& o) const { return bounds_ == o.bounds_; }


 private:
  std::vector<std::size_t> bounds_;
};

/// The items [first, second) thread t of a team of nt takes: blocks->begin(t) .. end(t) when `blocks` covers n items
/// for nt threads, otherwise an even split (aligned to 2).
inline std::pair<std::size_t, std::size_t> owned_range(const ThreadBlocks* blocks, std::size_t n, int t, int nt) {
  if (blocks && blocks->size() == n && blocks->threads() == nt) return {blocks->begin(t), blocks->end(t)};
  return {ThreadBlocks::even_bound(n, t, nt), ThreadBlocks::even_bound(n, t + 1, nt)};
}

/// Calls f(i) for every i in [0, n): serially below `min_parallel` items, else in parallel, thread t taking its
/// owned_range. f must not throw.
template <class F>
void for_each_owned(const ThreadBlocks* blocks, std::size_t n, std::size_t min_parallel, F&& f) {
  if (n < min_parallel || omp_get_max_threads() == 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
#pragma omp parallel
  {
    const auto [lo, hi] = owned_range(blocks, n, omp_get_thread_num(), omp_get_num_threads());
    for (std::size_t i = lo; i < hi; ++i) f(i);
  }
}

}  // namespace ridgedem
