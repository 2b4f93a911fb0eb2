// ridgedem/contact/broad_phase.cpp — see broad_phase.hpp.
#include "contact/broad_phase.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

#include "contact/contact_history.hpp"
#include "core/error.hpp"

namespace ridgedem::contact {

namespace {
/// Counting sort of (cell, body) memberships into CSR (start: ncells + 1 offsets, items: body ids per cell, in
/// `bodies` order). visit(k, emit) must call emit(c) for every cell c that body k covers, the same way each time.
/// Median of the bodies' inflated extents (the "large body" threshold is a multiple of it); `scratch` keeps its
/// capacity across rebuilds.
double median_extent(const std::vector<double>& extent, std::vector<double>& scratch) {
  if (extent.empty()) return 0.0;
  scratch.assign(extent.begin(), extent.end());
  std::nth_element(scratch.begin(), scratch.begin() + scratch.size() / 2, scratch.end());
  return scratch[scratch.size() / 2];
}

/// The uniform grid over the small bodies: their bounding box, a cell edge starting at their largest extent (so a
/// body covers at most 2 cells per axis) and enlarged by 1.26 until there are at most ~4 cells per body. With a
/// period > 0 the y axis has whole cells per period instead of covering the bounding box.
struct Grid {
  Vec3 lo, hi;
  double cell = 0.0;
  Eigen::Array3i nd;
};
Grid small_body_grid(const std::vector<std::int32_t>& small, const std::vector<geometry::Aabb>& box,
                     const std::vector<double>& extent, double period) {
  Grid g;
  g.lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  g.hi = -g.lo;
  for (std::int32_t k : small) {
    g.lo = g.lo.cwiseMin(box[k].lo);
    g.hi = g.hi.cwiseMax(box[k].hi);
    g.cell = std::max(g.cell, extent[k]);
  }
  g.cell = std::max(g.cell, 1e-12 * std::max(1.0, (g.hi - g.lo).maxCoeff()));
  auto dims = [&](double c) {
    Eigen::Array3i d;
    for (int a = 0; a < 3; ++a) d[a] = std::max(1, static_cast<int>(std::floor((g.hi[a] - g.lo[a]) / c)) + 1);
    if (period > 0.0) d[1] = std::max(1, static_cast<int>(std::floor(period / c)));  // y: whole cells per period
    return d;
  };
  g.nd = dims(g.cell);
  const double max_cells = 4.0 * static_cast<double>(small.size()) + 64.0;
  while (static_cast<double>(g.nd[0]) * g.nd[1] * g.nd[2] > max_cells) {
    g.cell *= 1.26;
    g.nd = dims(g.cell);
  }
  return g;
}

/// The keys of all `parts` in ascending order, into `out` (the same as concatenating and std::sort, as the keys are
/// unique): a counting sort by the first body (n bodies), then each body's few second bodies sorted in place. The
/// pair lists of a rubble pile run to 1e5 keys, which std::sort took 1.8 ms a rebuild for on the lab S1 scene.
void sort_keys(const std::vector<std::vector<std::uint64_t>>& parts, std::size_t n, std::vector<std::int32_t>& start,
               std::vector<std::uint64_t>& out) {
  start.assign(n + 1, 0);
  std::size_t total = 0;
  for (const auto& part : parts) {
    total += part.size();
    for (const std::uint64_t k : part) ++start[static_cast<std::size_t>(key_first(k)) + 1];
  }
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  out.resize(total);
  for (const auto& part : parts)
    for (const std::uint64_t k : part) {
      std::int32_t& slot = start[static_cast<std::size_t>(key_first(k))];
      out[static_cast<std::size_t>(slot++)] = k;
    }
  // start[i] now is the end of body i's run, i.e. the beginning of body i + 1's
  std::int32_t b = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t e = start[i];
    if (e - b > 1) std::sort(out.begin() + b, out.begin() + e);
    b = e;
  }
}

template <class Visit>
void fill_cells(std::size_t ncells, const std::vector<std::int32_t>& bodies, const Visit& visit,
                std::vector<std::int32_t>& start, std::vector<std::int32_t>& items) {
  start.assign(ncells + 1, 0);
  for (std::int32_t k : bodies) visit(k, [&](std::size_t c) { ++start[c + 1]; });
  for (std::size_t c = 0; c < ncells; ++c) start[c + 1] += start[c];
  items.resize(start[ncells]);
  for (std::int32_t k : bodies) visit(k, [&](std::size_t c) { items[start[c]++] = k; });
  for (std::size_t c = ncells; c > 0; --c) start[c] = start[c - 1];  // restore the starts advanced while filling
  start[0] = 0;
}
}  // namespace

BroadPhase::BroadPhase(double skin, double large_body_factor) : skin_(skin), large_factor_(large_body_factor) {}

void BroadPhase::set_exclusion(Exclusion predicate) {
  exclude_ = std::move(predicate);
  dirty_ = true;
}

void BroadPhase::set_excluded_pairs(std::vector<std::uint64_t> sorted_keys) {
  excluded_ = std::move(sorted_keys);
  dirty_ = true;
}

void BroadPhase::set_periodic_y(double period, std::vector<std::uint8_t> y_invariant) {
  if (!(period >= 0.0) || !std::isfinite(period))
    throw InputError("contact.period_y", std::to_string(period), "must be zero (off) or a positive period [m]");
  period_ = period;
  y_invariant_ = std::move(y_invariant);
  dirty_ = true;
}

std::int32_t BroadPhase::shift_of(std::size_t k, std::uint64_t key) const {
  if (shifts_.empty()) return 0;
  if (k < pairs_.size() && pairs_[k] == key) return shifts_[k];
  const auto it = std::lower_bound(pairs_.begin(), pairs_.end(), key);
  return (it != pairs_.end() && *it == key) ? shifts_[it - pairs_.begin()] : 0;
}

bool BroadPhase::update(const ParticleState& s, const geometry::PosedShapes& shapes, const ParticleOwners* owners) {
  const std::size_t n = s.size();
  if (!dirty_ && x0_.size() == n) {
    // By the integrator's particle owners: a serial pass would pull every particle's x and q into one core's cache
    // each step (core/particle_owners.hpp).
    const double dmax = max_owned(owners, n, 256, 0.0, [&](std::size_t k) {
      const Quat dq = s.q[k] * q0_[k].conjugate();
      return (s.x[k] - x0_[k]).norm() + 2.0 * radius_[k] * dq.vec().norm();
    });
    max_disp_ = dmax;
    if (dmax <= 0.5 * skin_) return false;
  }
  rebuild(s, shapes);
  return true;
}

bool BroadPhase::keep(const ParticleState& s, std::int32_t i, std::int32_t j) const {
  if (!s.is_free(i) && !s.is_free(j)) return false;
  if (!excluded_.empty() && std::binary_search(excluded_.begin(), excluded_.end(), pair_key(i, j))) return false;
  if (exclude_ && exclude_(i, j)) return false;
  return true;
}

void BroadPhase::rebuild(const ParticleState& s, const geometry::PosedShapes& shapes) {
  const std::int32_t n = static_cast<std::int32_t>(s.size());
  ++rebuilds_;
  dirty_ = false;
  max_disp_ = 0.0;
  x0_ = s.x;
  q0_ = s.q;
  radius_.resize(n);
  box_.resize(n);
  extent_.resize(n);
  const double h = 0.5 * skin_;
  for (std::int32_t k = 0; k < n; ++k) {
    const auto& body = shapes.body[s.shape[k]];
    double r2 = 0.0;
    for (int v = 0; v < body.num_vertices(); ++v) r2 = std::max(r2, body.vertex(v).squaredNorm());
    radius_[k] = std::sqrt(r2);
    geometry::Aabb b = shapes.aabb[k];
    b.lo.array() -= h;
    b.hi.array() += h;
    box_[k] = b;
    extent_[k] = (b.hi - b.lo).maxCoeff();
  }
  shifts_.clear();
  if (period_ > 0.0) {
    rebuild_periodic(s);
    return;
  }

  // Large bodies: extent > factor x median extent.
  small_.clear();
  large_.clear();
  const double median = median_extent(extent_, median_scratch_);
  for (std::int32_t k = 0; k < n; ++k) {
    const bool finite = std::isfinite(extent_[k]);
    if (!finite || extent_[k] > large_factor_ * median) large_.push_back(k);
    else small_.push_back(k);
  }

  const int nthreads = omp_get_max_threads();
  thread_pairs_.resize(nthreads);
  for (auto& t : thread_pairs_) t.clear();

  if (!small_.empty()) {
    // Grid over the small bodies.
    const Grid grid = small_body_grid(small_, box_, extent_, 0.0);
    const Vec3& lo = grid.lo;
    const double cell = grid.cell;
    const Eigen::Array3i& nd = grid.nd;
    const double inv = 1.0 / cell;
    auto coord = [&](double v, int a) {
      return std::clamp(static_cast<int>(std::floor((v - lo[a]) * inv)), 0, nd[a] - 1);
    };
    const std::size_t ncells = static_cast<std::size_t>(nd[0]) * nd[1] * nd[2];
    auto cell_id = [&](int cx, int cy, int cz) {
      return (static_cast<std::size_t>(cz) * nd[1] + cy) * nd[0] + cx;
    };
    // Counting sort of (cell, body) memberships into CSR.
    fill_cells(
        ncells, small_,
        [&](std::int32_t k, const auto& emit) {
          const auto& b = box_[k];
          const int x0 = coord(b.lo.x(), 0), x1 = coord(b.hi.x(), 0);
          const int y0 = coord(b.lo.y(), 1), y1 = coord(b.hi.y(), 1);
          const int z0 = coord(b.lo.z(), 2), z1 = coord(b.hi.z(), 2);
          for (int cz = z0; cz <= z1; ++cz)
            for (int cy = y0; cy <= y1; ++cy)
              for (int cx = x0; cx <= x1; ++cx) emit(cell_id(cx, cy, cz));
        },
        cell_start_, cell_items_);
#pragma omp parallel if (small_.size() > 256)
    {
      auto& out = thread_pairs_[omp_get_thread_num()];
#pragma omp for schedule(dynamic, 64)
      for (std::size_t c = 0; c < ncells; ++c) {
        const int b0 = cell_start_[c], b1 = cell_start_[c + 1];
        for (int p = b0; p < b1; ++p) {
          const std::int32_t a = cell_items_[p];
          for (int r = p + 1; r < b1; ++r) {
            const std::int32_t b = cell_items_[r];
            if (!box_[a].overlaps(box_[b])) continue;
            const Vec3 corner = box_[a].lo.cwiseMax(box_[b].lo);
            if (cell_id(coord(corner.x(), 0), coord(corner.y(), 1), coord(corner.z(), 2)) != c) continue;
            const std::int32_t i = std::min(a, b), j = std::max(a, b);
            if (s.is_free(i) || s.is_free(j)) out.push_back(pair_key(i, j));
          }
        }
      }
    }
  }

  // Large bodies against everything (each large-large pair once).
  const std::int32_t nl = static_cast<std::int32_t>(large_.size());
#pragma omp parallel if (large_.size() * (small_.size() + large_.size()) > 4096)
  {
    auto& out = thread_pairs_[omp_get_thread_num()];
#pragma omp for schedule(dynamic, 1)
    for (std::int32_t li = 0; li < nl; ++li) {
      const std::int32_t L = large_[li];
      for (std::int32_t k : small_) {
        if (!box_[L].overlaps(box_[k])) continue;
        const std::int32_t i = std::min(L, k), j = std::max(L, k);
        if (s.is_free(i) || s.is_free(j)) out.push_back(pair_key(i, j));
      }
      for (std::int32_t lj = li + 1; lj < nl; ++lj) {
        const std::int32_t k = large_[lj];
        if (!box_[L].overlaps(box_[k])) continue;
        const std::int32_t i = std::min(L, k), j = std::max(L, k);
        if (s.is_free(i) || s.is_free(j)) out.push_back(pair_key(i, j));
      }
    }
  }

  sort_keys(thread_pairs_, static_cast<std::size_t>(n), first_start_, pairs_);
  // Exclusions, serially (the predicate need not be thread-safe).
  if (exclude_ || !excluded_.empty()) {
    pairs_.erase(std::remove_if(pairs_.begin(), pairs_.end(),
                                [&](std::uint64_t k) { return !keep(s, key_first(k), key_second(k)); }),
                 pairs_.end());
  }
}

}  // namespace ridgedem::contact

// ---------------------------------------------------------------------------------------------------------
// Periodic along y (see the header): minimum-image pairs with their image shifts.
namespace ridgedem::contact {

namespace {
inline std::int64_t floor_mod(std::int64_t a, std::int64_t m) {
  const std::int64_t r = a % m;
  return r < 0 ? r + m : r;
}
}  // namespace

void BroadPhase::rebuild_periodic(const ParticleState& s) {
  const std::int32_t n = static_cast<std::int32_t>(s.size());
  const double W = period_;
  auto invariant = [&](std::int32_t k) {
    return static_cast<std::size_t>(k) < y_invariant_.size() && y_invariant_[k] != 0;
  };
  wrap_.assign(n, 0);
  ywlo_.assign(n, 0.0);
  ywhi_.assign(n, 0.0);
  ylo_cell_.assign(n, 0);
  yhi_cell_.assign(n, 0);

  // Classification: y-invariant bodies are always "large" (tested at shift 0 against everything).
  small_.clear();
  large_.clear();
  const double median = median_extent(extent_, median_scratch_);
  for (std::int32_t k = 0; k < n; ++k) {
    if (invariant(k)) {
      large_.push_back(k);
      continue;
    }
    const double ey = box_[k].hi.y() - box_[k].lo.y();
    if (!(ey < 0.5 * W))
      throw GeometryError("broad phase: body " + std::to_string(k) + " spans " + std::to_string(ey) +
                          " m along y (inflated), not below half the period " + std::to_string(W) +
                          " m; mark it y-invariant or use a wider periodic strip");
    wrap_[k] = static_cast<std::int64_t>(std::floor(box_[k].lo.y() / W));
    ywlo_[k] = box_[k].lo.y() - wrap_[k] * W;
    ywhi_[k] = box_[k].hi.y() - wrap_[k] * W;
    if (!std::isfinite(extent_[k]) || extent_[k] > large_factor_ * median) large_.push_back(k);
    else small_.push_back(k);
  }

  // Two non-invariant bodies: x/z overlap and the one image shift t of b's wrapped box meeting a's; on success
  // `shift` is the shift of b's image relative to the real b.
  auto match = [&](std::int32_t a, std::int32_t b, int& t_out, std::int32_t& shift) {
    const auto &A = box_[a], &B = box_[b];
    if (!(A.lo.x() <= B.hi.x() && B.lo.x() <= A.hi.x() && A.lo.z() <= B.hi.z() && B.lo.z() <= A.hi.z()))
      return false;
    for (int t = -1; t <= 1; ++t) {
      if (ywlo_[a] <= ywhi_[b] + t * W && ywlo_[b] + t * W <= ywhi_[a]) {
        t_out = t;
        shift = static_cast<std::int32_t>(t + wrap_[a] - wrap_[b]);
        return true;
      }
    }
    return false;
  };
  auto emit = [&](std::vector<std::pair<std::uint64_t, std::int32_t>>& out, std::int32_t a, std::int32_t b,
                  std::int32_t shift_b) {
    if (!s.is_free(a) && !s.is_free(b)) return;
    if (a < b) out.emplace_back(pair_key(a, b), shift_b);
    else out.emplace_back(pair_key(b, a), -shift_b);
  };

  const int nthreads = omp_get_max_threads();
  thread_shifted_.resize(nthreads);
  for (auto& t : thread_shifted_) t.clear();

  if (!small_.empty()) {
    const Grid grid = small_body_grid(small_, box_, extent_, W);
    const Vec3& lo = grid.lo;
    const double cell = grid.cell;
    const Eigen::Array3i& nd = grid.nd;
    const double inv = 1.0 / cell;
    const double cell_y = W / nd[1], inv_y = 1.0 / cell_y, pad = 1e-9 * W;
    const std::int64_t ny = nd[1];
    auto coord = [&](double v, int a) {
      return std::clamp(static_cast<int>(std::floor((v - lo[a]) * inv)), 0, nd[a] - 1);
    };
    for (std::int32_t k : small_) {
      ylo_cell_[k] = static_cast<std::int64_t>(std::floor((ywlo_[k] - pad) * inv_y));
      yhi_cell_[k] = static_cast<std::int64_t>(std::floor((ywhi_[k] + pad) * inv_y));
    }
    const std::size_t ncells = static_cast<std::size_t>(nd[0]) * nd[1] * nd[2];
    auto cell_id = [&](int cx, std::int64_t cy, int cz) {
      return (static_cast<std::size_t>(cz) * nd[1] + static_cast<std::size_t>(cy)) * nd[0] + cx;
    };
    fill_cells(
        ncells, small_,
        [&](std::int32_t k, const auto& emit) {
          const auto& b = box_[k];
          const int x0 = coord(b.lo.x(), 0), x1 = coord(b.hi.x(), 0);
          const int z0 = coord(b.lo.z(), 2), z1 = coord(b.hi.z(), 2);
          std::int64_t y0 = ylo_cell_[k], y1 = yhi_cell_[k];
          if (y1 - y0 + 1 >= ny) {  // the range wraps onto itself: every y cell once
            y0 = 0;
            y1 = ny - 1;
          }
          for (int cz = z0; cz <= z1; ++cz)
            for (std::int64_t yy = y0; yy <= y1; ++yy)
              for (int cx = x0; cx <= x1; ++cx) emit(cell_id(cx, floor_mod(yy, ny), cz));
        },
        cell_start_, cell_items_);
#pragma omp parallel if (small_.size() > 256)
    {
      auto& out = thread_shifted_[omp_get_thread_num()];
#pragma omp for schedule(dynamic, 64)
      for (std::size_t c = 0; c < ncells; ++c) {
        const int b0 = cell_start_[c], b1 = cell_start_[c + 1];
        if (b1 - b0 < 2) continue;
        const int cx = static_cast<int>(c % nd[0]);
        const std::int64_t cy = static_cast<std::int64_t>((c / nd[0]) % nd[1]);
        const int cz = static_cast<int>(c / (static_cast<std::size_t>(nd[0]) * nd[1]));
        for (int p = b0; p < b1; ++p) {
          const std::int32_t a = cell_items_[p];
          for (int r = p + 1; r < b1; ++r) {
            const std::int32_t b = cell_items_[r];
            int t = 0;
            std::int32_t shift = 0;
            if (!match(a, b, t, shift)) continue;
            // Report once: x and z by the lower corner as in the non-periodic grid, y by the lowest common
            // (unwrapped, integer) cell of a's range and the range of b's matching image.
            if (coord(std::max(box_[a].lo.x(), box_[b].lo.x()), 0) != cx) continue;
            if (coord(std::max(box_[a].lo.z(), box_[b].lo.z()), 2) != cz) continue;
            const std::int64_t common = std::max(ylo_cell_[a], ylo_cell_[b] + t * ny);
            if (floor_mod(common, ny) != cy) continue;
            emit(out, a, b, shift);
          }
        }
      }
    }
  }

  // Large bodies against everything (each large-large pair once); y-invariant bodies only at shift 0.
  const std::int32_t nl = static_cast<std::int32_t>(large_.size());
#pragma omp parallel if (large_.size() * (small_.size() + large_.size()) > 4096)
  {
    auto& out = thread_shifted_[omp_get_thread_num()];
    auto test = [&](std::int32_t L, std::int32_t k) {
      if (invariant(L) || invariant(k)) {
        if (box_[L].overlaps(box_[k])) emit(out, L, k, 0);
        return;
      }
      int t = 0;
      std::int32_t shift = 0;
      if (match(L, k, t, shift)) emit(out, L, k, shift);
    };
#pragma omp for schedule(dynamic, 1)
    for (std::int32_t li = 0; li < nl; ++li) {
      const std::int32_t L = large_[li];
      for (std::int32_t k : small_) test(L, k);
      for (std::int32_t lj = li + 1; lj < nl; ++lj) test(L, large_[lj]);
    }
  }

  std::vector<std::pair<std::uint64_t, std::int32_t>> all;
  for (const auto& t : thread_shifted_) all.insert(all.end(), t.begin(), t.end());
  std::sort(all.begin(), all.end());  // keys are unique (minimum image), so this is the key order
  pairs_.clear();
  shifts_.clear();
  for (const auto& [key, shift] : all) {
    if ((exclude_ || !excluded_.empty()) && !keep(s, key_first(key), key_second(key))) continue;
    pairs_.push_back(key);
    shifts_.push_back(shift);
  }
}

}  // namespace ridgedem::contact
