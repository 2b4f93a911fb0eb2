// ridgedem/contact/broad_phase.cpp — see broad_phase.hpp.
#include "contact/broad_phase.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

#include "contact/contact_history.hpp"

namespace ridgedem::contact {

BroadPhase::BroadPhase(double skin, double large_body_factor) : skin_(skin), large_factor_(large_body_factor) {}

void BroadPhase::set_exclusion(Exclusion predicate) {
  exclude_ = std::move(predicate);
  dirty_ = true;
}

void BroadPhase::set_excluded_pairs(std::vector<std::uint64_t> sorted_keys) {
  excluded_ = std::move(sorted_keys);
  dirty_ = true;
}

bool BroadPhase::update(const ParticleState& s, const geometry::PosedShapes& shapes) {
  const std::size_t n = s.size();
  if (!dirty_ && x0_.size() == n) {
    double dmax = 0.0;
#pragma omp parallel for schedule(static) reduction(max : dmax) if (n > 4096)
    for (std::size_t k = 0; k < n; ++k) {
      const Quat dq = s.q[k] * q0_[k].conjugate();
      const double d = (s.x[k] - x0_[k]).norm() + 2.0 * radius_[k] * dq.vec().norm();
      dmax = std::max(dmax, d);
    }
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

  // Large bodies: extent > factor x median extent.
  small_.clear();
  large_.clear();
  double median = 0.0;
  if (n > 0) {
    std::vector<double> e(extent_.begin(), extent_.end());
    std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
    median = e[e.size() / 2];
  }
  for (std::int32_t k = 0; k < n; ++k) {
    const bool finite = std::isfinite(extent_[k]);
    if (!finite || extent_[k] > large_factor_ * median) large_.push_back(k);
    else small_.push_back(k);
  }

  // Grid over the small bodies.
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  double cell = 0.0;
  for (std::int32_t k : small_) {
    lo = lo.cwiseMin(box_[k].lo);
    hi = hi.cwiseMax(box_[k].hi);
    cell = std::max(cell, extent_[k]);
  }
  const int nthreads = omp_get_max_threads();
  thread_pairs_.resize(nthreads);
  for (auto& t : thread_pairs_) t.clear();

  if (!small_.empty()) {
    cell = std::max(cell, 1e-12 * std::max(1.0, (hi - lo).maxCoeff()));
    auto dims = [&](double c) {
      Eigen::Array3i d;
      for (int a = 0; a < 3; ++a) d[a] = std::max(1, static_cast<int>(std::floor((hi[a] - lo[a]) / c)) + 1);
      return d;
    };
    Eigen::Array3i nd = dims(cell);
    const double max_cells = 4.0 * static_cast<double>(small_.size()) + 64.0;
    while (static_cast<double>(nd[0]) * nd[1] * nd[2] > max_cells) {
      cell *= 1.26;
      nd = dims(cell);
    }
    const double inv = 1.0 / cell;
    auto coord = [&](double v, int a) {
      return std::clamp(static_cast<int>(std::floor((v - lo[a]) * inv)), 0, nd[a] - 1);
    };
    const std::size_t ncells = static_cast<std::size_t>(nd[0]) * nd[1] * nd[2];
    auto cell_id = [&](int cx, int cy, int cz) {
      return (static_cast<std::size_t>(cz) * nd[1] + cy) * nd[0] + cx;
    };
    // Counting sort of (cell, body) memberships into CSR.
    cell_start_.assign(ncells + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) {
        for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
        cell_items_.resize(cell_start_[ncells]);
      }
      for (std::int32_t k : small_) {
        const auto& b = box_[k];
        const int x0 = coord(b.lo.x(), 0), x1 = coord(b.hi.x(), 0);
        const int y0 = coord(b.lo.y(), 1), y1 = coord(b.hi.y(), 1);
        const int z0 = coord(b.lo.z(), 2), z1 = coord(b.hi.z(), 2);
        for (int cz = z0; cz <= z1; ++cz)
          for (int cy = y0; cy <= y1; ++cy)
            for (int cx = x0; cx <= x1; ++cx) {
              const std::size_t c = cell_id(cx, cy, cz);
              if (pass == 0) ++cell_start_[c + 1];
              else cell_items_[cell_start_[c]++] = k;
            }
      }
      if (pass == 1) {  // restore starts (they were advanced while filling)
        for (std::size_t c = ncells; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
        cell_start_[0] = 0;
      }
    }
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

  pairs_.clear();
  for (const auto& t : thread_pairs_) pairs_.insert(pairs_.end(), t.begin(), t.end());
  std::sort(pairs_.begin(), pairs_.end());
  // Exclusions, serially (the predicate need not be thread-safe).
  if (exclude_ || !excluded_.empty()) {
    pairs_.erase(std::remove_if(pairs_.begin(), pairs_.end(),
                                [&](std::uint64_t k) { return !keep(s, key_first(k), key_second(k)); }),
                 pairs_.end());
  }
}

}  // namespace ridgedem::contact
