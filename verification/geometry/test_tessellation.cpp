// Rung `geometry` — floe tessellation: 2D centroidal Voronoi prisms and their shared faces (MODEL.md §1.2, §2.1).
//
// Claims and independent references:
//  1. Partition: the prisms tile the floe, Σ V_i = L_f·W·h, every cell convex with V_i = A_i·h > 0. Exact up to
//     round-off: each Voronoi vertex is computed independently by the cells that share it, in coordinates local
//     to their generators (error ~1e-16·d̄), so the sum is exact to kAccumulated (1e-12) relative.
//  2. Adjacency: every lateral prism face not on the floe boundary is matched by exactly one face of another cell
//     with the same centroid, the same area and the opposite normal (found geometrically, by brute force over a
//     hash grid — independent of the tessellator's bookkeeping); the listed faces are exactly the matched pairs
//     wider than sliver_rel·d̄, and the remaining matched pairs are the reported slivers. Tolerance 1e-10·d̄ on
//     positions and 1e-10·d̄·h on areas: shared vertices are two independent intersections of the same bisector
//     lines (conditioning ~1/sin of the Voronoi angle, ≤ 1e3 even for near-degenerate vertices).
//  3. Lloyd (Lloyd 1982; Du, Faber & Gunzburger 1999 §2.3): the energy E = Σ∫_{V_i}|x − z_i|² decreases strictly
//     every iteration (the decrease per step is ≥ Σ A_i|c_i − z_i|², far above round-off while moving); at the
//     end E is bounded below by Fejes Tóth's sum-of-moments theorem (a rectangle is a convex polygon with ≤ 6
//     sides): E ≥ N·2G·(A/N)² with G = 5/(36√3) the dimensionless second moment of the regular hexagon; a CVT
//     exceeds it only by boundary layers and residual disorder, a few per cent here (we allow 5 %).
//  4. Size: the realised mean neighbour (centroid–centroid) distance is within 2 % of d̄ (MODEL.md §1.2 item 2;
//     the correction passes aim at 1 %).
//  5. Reproducibility: the same seed gives the same floe bit for bit (also with 1 vs 2 OpenMP threads), a
//     different seed a different one.
//  6. Uneven front (MODEL.md §1.2 item 5): no generator beyond L_f + a(y) ≤ L_f + A, the front varies by a
//     sizeable fraction of d̄ along y, the rear (x = 0) and lateral (y = 0, W) edges are straight and fully covered.
//  7. Convergence: at a converged CVT the generators coincide with the centroids, RMS |c − z| < tol·d̄.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <map>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "common/tolerance.hpp"
#include "geometry/floe_tessellation.hpp"
#include "geometry/mass_properties.hpp"

using namespace ridgedem;
using namespace ridgedem::geometry;
using verify::kAccumulated;

namespace {
constexpr double kHexG = 5.0 / (36.0 * 1.7320508075688772);  // dimensionless second moment, regular hexagon

FloeTessellationParams small_floe(std::uint64_t seed = 3) {
  FloeTessellationParams p;
  const double h = 0.095;  // LS thickness [m] (MODEL.md §1.2: d̄ = 1.5 h)
  p.length = 3.0;
  p.width = 2.0;
  p.mean_size = 1.5 * h;
  p.z_bottom = -0.93 * h;
  p.z_top = 0.07 * h;
  p.seed = seed;
  p.lloyd_max_iter = 400;
  return p;
}

struct LateralFace {
  int cell;
  Vec3 centroid, normal;
  double area;
};

std::vector<LateralFace> lateral_faces(const FloeTessellation& t) {
  std::vector<LateralFace> out;
  for (int c = 0; c < static_cast<int>(t.cells.size()); ++c) {
    const auto& s = t.cells[c].shape;
    for (int f = 0; f < s.num_faces(); ++f) {
      if (std::abs(s.normal(f).z()) > 0.5) continue;
      Vec3 a = Vec3::Zero(), m = Vec3::Zero();
      for (int k = 0; k < s.face_size(f); ++k) {
        a += s.vertex(s.face_vertex(f, k)).cross(s.vertex(s.face_vertex(f, (k + 1) % s.face_size(f))));
        m += s.vertex(s.face_vertex(f, k));
      }
      out.push_back({c, m / s.face_size(f), s.normal(f), 0.5 * a.norm()});
    }
  }
  return out;
}

bool same_bits(const FloeTessellation& a, const FloeTessellation& b) {
  if (a.cells.size() != b.cells.size() || a.faces.size() != b.faces.size()) return false;
  for (std::size_t i = 0; i < a.cells.size(); ++i) {
    const auto &x = a.cells[i], &y = b.cells[i];
    if (x.polygon != y.polygon || x.generator != y.generator || x.area != y.area || x.edge_neighbour != y.edge_neighbour)
      return false;
    for (int v = 0; v < x.shape.num_vertices(); ++v)
      if (x.shape.vertex(v) != y.shape.vertex(v)) return false;
  }
  for (std::size_t f = 0; f < a.faces.size(); ++f) {
    const auto &x = a.faces[f], &y = b.faces[f];
    if (x.i != y.i || x.j != y.j || x.width != y.width || x.centroid != y.centroid || x.normal != y.normal) return false;
  }
  return a.stats.energy == b.stats.energy;
}

void check_partition_and_faces(const FloeTessellation& t, bool straight_front) {
  const auto& P = t.params;
  const double h = P.z_top - P.z_bottom, d = P.mean_size;
  const double lf = P.length, w = P.width;
  double vsum = 0.0, asum = 0.0;
  for (const auto& c : t.cells) {
    const double v = volume(c.shape);
    REQUIRE(v > 0.0);
    REQUIRE(verify::rel_diff(v, c.area * h) < kAccumulated);
    const int m = static_cast<int>(c.polygon.size());
    for (int k = 0; k < m; ++k) {  // convex, counter-clockwise
      const Vec2 e0 = c.polygon[(k + 1) % m] - c.polygon[k], e1 = c.polygon[(k + 2) % m] - c.polygon[(k + 1) % m];
      REQUIRE(e0.x() * e1.y() - e0.y() * e1.x() >= -1e-12 * d * d);
      REQUIRE(c.polygon[k].x() >= 0.0);
      REQUIRE(c.polygon[k].y() >= 0.0);
      REQUIRE(c.polygon[k].y() <= w);
      if (straight_front) REQUIRE(c.polygon[k].x() <= lf);
    }
    vsum += v;
    asum += c.area;
  }
  if (straight_front) {
    REQUIRE(verify::rel_diff(vsum, lf * w * h) < kAccumulated);
    REQUIRE(verify::rel_diff(asum, lf * w) < kAccumulated);
  }

  // Brute-force geometric matching of lateral faces through a hash grid of spacing d̄.
  const auto faces = lateral_faces(t);
  std::map<std::pair<long, long>, std::vector<int>> grid;
  auto key = [&](const Vec3& x) { return std::make_pair(std::lround(x.x() / d), std::lround(x.y() / d)); };
  for (int k = 0; k < static_cast<int>(faces.size()); ++k) grid[key(faces[k].centroid)].push_back(k);
  const double pos_tol = 1e-10 * d, area_tol = 1e-10 * d * h;
  std::map<std::pair<int, int>, int> matched;  // (i<j) -> face index in cell i
  for (int k = 0; k < static_cast<int>(faces.size()); ++k) {
    const auto& f = faces[k];
    const bool on_boundary = f.centroid.x() == 0.0 || f.centroid.y() == 0.0 || f.centroid.y() == w ||
                             (straight_front && f.centroid.x() == lf);
    int hits = 0, other = -1;
    const auto [gx, gy] = key(f.centroid);
    for (long ix = gx - 1; ix <= gx + 1; ++ix)
      for (long iy = gy - 1; iy <= gy + 1; ++iy) {
        const auto it = grid.find({ix, iy});
        if (it == grid.end()) continue;
        for (int q : it->second) {
          if (faces[q].cell == f.cell) continue;
          if ((faces[q].centroid - f.centroid).norm() <= pos_tol && faces[q].normal.dot(f.normal) < -1.0 + 1e-12) {
            ++hits;
            other = q;
          }
        }
      }
    if (on_boundary) {
      REQUIRE(hits == 0);
      continue;
    }
    if (!straight_front && hits == 0) continue;  // a face towards a removed cell beyond the front
    INFO("cell " << f.cell << " face at " << f.centroid.transpose());
    REQUIRE(hits == 1);
    REQUIRE(std::abs(faces[other].area - f.area) <= area_tol);
    if (f.cell < faces[other].cell) matched[{f.cell, faces[other].cell}] = k;
  }
  // The listed faces are exactly the matched pairs wider than the sliver threshold.
  int wide = 0, narrow = 0;
  for (const auto& [ij, k] : matched) (faces[k].area >= P.sliver_rel * d * h ? wide : narrow)++;
  REQUIRE(static_cast<int>(t.faces.size()) == wide);
  REQUIRE(t.stats.slivers_dropped == narrow);
  for (const auto& f : t.faces) {
    REQUIRE(f.i < f.j);
    const auto it = matched.find({f.i, f.j});
    REQUIRE(it != matched.end());
    const auto& g = faces[it->second];
    REQUIRE((g.centroid - f.centroid).norm() <= pos_tol);
    REQUIRE(g.normal.dot(f.normal) > 1.0 - 1e-12);
    REQUIRE(std::abs(g.area - f.area) <= area_tol);
    REQUIRE(std::abs(f.area - f.width * h) <= area_tol);
    REQUIRE(f.width >= P.sliver_rel * d);
  }
}
}  // namespace

TEST_CASE("CVT prisms tile the floe and share faces pairwise", "[geometry][tessellation]") {
  const auto p = small_floe();
  const auto t = tessellate_floe(p);
  INFO("N " << t.stats.cells << " iterations " << t.stats.lloyd_iterations);
  REQUIRE(t.stats.converged);
  const double n_hex = p.length * p.width / (0.5 * std::sqrt(3.0) * p.mean_size * p.mean_size);
  REQUIRE(std::abs(t.stats.cells - n_hex) <= 0.5);
  check_partition_and_faces(t, true);

  // Lloyd energy: strictly decreasing; final value within 5 % above Fejes Tóth's hexagon bound.
  const auto& E = t.stats.energy;
  REQUIRE(E.size() == static_cast<std::size_t>(t.stats.lloyd_iterations + 1));
  for (std::size_t k = 1; k < E.size(); ++k) REQUIRE(E[k] < E[k - 1]);
  const double area = p.length * p.width, n = t.stats.cells;
  const double e_hex = n * 2.0 * kHexG * (area / n) * (area / n);
  INFO("E/E_hex " << E.back() / e_hex);
  REQUIRE(E.back() >= e_hex);
  REQUIRE(E.back() <= 1.05 * e_hex);

  // Generators coincide with centroids at convergence.
  double m2 = 0.0, mmax = 0.0;
  for (const auto& c : t.cells) {
    m2 += (c.centroid - c.generator).squaredNorm();
    mmax = std::max(mmax, (c.centroid - c.generator).norm());
  }
  REQUIRE(std::sqrt(m2 / n) < p.lloyd_tol * p.mean_size);
  REQUIRE(mmax < 20 * p.lloyd_tol * p.mean_size);
}

TEST_CASE("over-relaxed Lloyd keeps the energy monotone and reaches the same quality sooner",
          "[geometry][tessellation]") {
  auto p = small_floe(3);
  const auto plain = tessellate_floe(p);
  p.lloyd_relaxation = 1.8;
  const auto t = tessellate_floe(p);
  REQUIRE(t.stats.converged);
  REQUIRE(t.stats.lloyd_iterations < plain.stats.lloyd_iterations);
  const auto& E = t.stats.energy;
  for (std::size_t k = 1; k < E.size(); ++k) REQUIRE(E[k] < E[k - 1]);
  const double area = p.length * p.width, n = t.stats.cells;
  const double e_hex = n * 2.0 * kHexG * (area / n) * (area / n);
  REQUIRE(E.back() >= e_hex);
  REQUIRE(E.back() <= 1.05 * e_hex);
  check_partition_and_faces(t, true);
}

TEST_CASE("mean neighbour distance hits the target size", "[geometry][tessellation]") {
  auto p = small_floe(11);
  p.length = 4.0;
  const auto plain = tessellate_floe(p);
  INFO("uncorrected d/d̄ − 1 = " << plain.stats.mean_neighbour_distance / p.mean_size - 1);
  CHECK(std::abs(plain.stats.mean_neighbour_distance / p.mean_size - 1) < 0.02);
  p.size_passes = 2;
  const auto t = tessellate_floe(p);
  INFO("corrected d/d̄ − 1 = " << t.stats.mean_neighbour_distance / p.mean_size - 1 << " after "
                               << t.stats.size_passes << " passes");
  REQUIRE(std::abs(t.stats.mean_neighbour_distance / p.mean_size - 1) < 0.02);
  REQUIRE(std::abs(t.stats.mean_generator_distance / t.stats.mean_neighbour_distance - 1) < 1e-3);
}

TEST_CASE("same seed, same floe bit for bit; other seed, other floe", "[geometry][tessellation]") {
  const auto a = tessellate_floe(small_floe(5));
  const auto b = tessellate_floe(small_floe(5));
  REQUIRE(same_bits(a, b));
#ifdef _OPENMP
  // Thread-count independence needs a floe large enough to run the cells in parallel (≥ 4096 cells); a few
  // Lloyd steps suffice to exercise it.
  auto big = small_floe(5);
  big.length = 25.0;
  big.width = 4.0;
  big.lloyd_max_iter = 3;
  const auto b1 = tessellate_floe(big);
  REQUIRE(b1.stats.cells > 4096);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(threads == 1 ? 2 : 1);
  const auto b2 = tessellate_floe(big);
  omp_set_num_threads(threads);
  REQUIRE(same_bits(b1, b2));
#endif
  const auto d = tessellate_floe(small_floe(6));
  REQUIRE_FALSE(same_bits(a, d));
  REQUIRE(a.cells[0].generator != d.cells[0].generator);
}

TEST_CASE("uneven front: whole cells behind a random profile, other edges straight", "[geometry][tessellation]") {
  auto p = small_floe(8);
  p.uneven_front = true;
  p.front_amplitude = p.mean_size;
  p.front_correlation = 3 * p.mean_size;
  const auto t = tessellate_floe(p);
  const double d = p.mean_size, lf = p.length, w = p.width;
  REQUIRE(t.stats.generators > t.stats.cells);
  double amax = -1e300;
  for (double y = 0; y <= w; y += 1e-3 * w) amax = std::max(amax, t.front(y));
  REQUIRE(amax <= p.front_amplitude);
  for (const auto& c : t.cells) {
    REQUIRE(c.generator.x() < lf + t.front(c.generator.y()));
    REQUIRE(c.generator.x() < lf + amax);
  }
  check_partition_and_faces(t, false);

  // Front position per strip of width d̄ along y: the largest x of the strip's cells. Not straight: its spread
  // is a sizeable fraction of the amplitude (a straight cut would give 0 spread at the clipped x = L_f).
  const int strips = static_cast<int>(w / d);
  std::vector<double> front(strips, 0.0);
  for (const auto& c : t.cells)
    for (const auto& v : c.polygon) {
      const int s = std::min(strips - 1, static_cast<int>(v.y() / d));
      front[s] = std::max(front[s], v.x());
    }
  const auto [lo, hi] = std::minmax_element(front.begin(), front.end());
  INFO("front range " << *hi - *lo);
  REQUIRE(*hi - *lo > 0.5 * d);
  for (double f : front) REQUIRE(f < lf + p.front_amplitude + 1.5 * d);

  // Rear and lateral edges: boundary edges lie exactly on x = 0, y = 0, y = W and cover them without gaps.
  double rear = 0.0, south = 0.0, north = 0.0, south_end = 0.0, north_end = 0.0;
  for (const auto& c : t.cells) {
    const int m = static_cast<int>(c.polygon.size());
    for (int k = 0; k < m; ++k) {
      const Vec2 a = c.polygon[k], b = c.polygon[(k + 1) % m];
      if (a.x() == 0.0 && b.x() == 0.0) rear += (b - a).norm();
      if (a.y() == 0.0 && b.y() == 0.0) {
        south += (b - a).norm();
        south_end = std::max({south_end, a.x(), b.x()});
      }
      if (a.y() == w && b.y() == w) {
        north += (b - a).norm();
        north_end = std::max({north_end, a.x(), b.x()});
      }
    }
  }
  REQUIRE(std::abs(rear - w) < 1e-12 * w);
  REQUIRE(std::abs(south - south_end) < 1e-12 * lf);
  REQUIRE(std::abs(north - north_end) < 1e-12 * lf);
  REQUIRE(south_end > lf - p.front_amplitude - d);
  REQUIRE(north_end > lf - p.front_amplitude - d);
}

TEST_CASE("lab-scale floe 25 m x 6 m, d = 0.14 m: size and time", "[geometry][tessellation][perf]") {
  FloeTessellationParams p;
  const double h = 0.14 / 1.5;
  p.length = 25.0;
  p.width = 6.0;
  p.mean_size = 0.14;
  p.z_bottom = -0.93 * h;
  p.z_top = 0.07 * h;
  p.seed = 1;
  p.lloyd_relaxation = 1.8;  // plain Lloyd stops at the 200-step cap here with RMS move 1.25e-3 d̄
  const auto t0 = std::chrono::steady_clock::now();
  const auto t = tessellate_floe(p);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("25 m x 6 m floe: N = " << t.stats.cells << ", " << t.stats.lloyd_iterations << " Lloyd iterations (final RMS move "
                               << t.stats.rms_move.back() / p.mean_size << " d), d/d̄ − 1 = "
                               << t.stats.mean_neighbour_distance / p.mean_size - 1 << ", " << t.faces.size()
                               << " faces, " << t.stats.slivers_dropped << " slivers, " << sec << " s wall");
  REQUIRE(t.stats.converged);
  REQUIRE(std::abs(t.stats.cells - 8837) <= 1);
  REQUIRE(std::abs(t.stats.mean_neighbour_distance / p.mean_size - 1) < 0.02);
  double vsum = 0.0;
  for (const auto& c : t.cells) vsum += c.area;
  REQUIRE(verify::rel_diff(vsum, p.length * p.width) < kAccumulated);
  for (std::size_t k = 1; k < t.stats.energy.size(); ++k) REQUIRE(t.stats.energy[k] < t.stats.energy[k - 1]);
}
