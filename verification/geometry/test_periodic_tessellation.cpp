// Rung `geometry` — the y-periodic floe tessellation (floe_tessellation.hpp, periodic_y; the ridging scene's
// `lateral = "periodic"`, MODEL.md §7.1 "periodic boundaries along the ridge length").
//
// Claims and independent references:
//  1. Voronoi property, checked by brute force (independent of the tessellator's Delaunay bookkeeping): every
//     vertex v of cell i is at least as close to its generator z_i as to any generator image z_j + k W e_y,
//     k ∈ {−1, 0, 1} (Okabe et al. 2000, Spatial Tessellations §2.2: the Voronoi cell of the periodic point set).
//     So the cells are disjoint modulo the period. Tolerance 1e-10·d̄: vertices are bisector intersections
//     computed in coordinates local to the generator (round-off ~1e-16·d̄, amplified ≤ ~1e3 at near-degenerate
//     vertices).
//  2. Tiling: Σ A_i = L_f·W exactly up to round-off (kAccumulated = 1e-12 relative: each area is a fan sum of
//     O(10) terms of local coordinates, summed over a few hundred cells). With 1 this means the cells tile the
//     strip exactly; no cell edge lies on y = 0 or y = W (the only boundary edges are the rear and front, or
//     with an uneven front the edges towards the removed cells beyond it).
//  3. Seam faces: faces with shift ≠ 0 exist (about L_f / d̄ per seam), and each listed face (i, j, k) is the
//     edge of cell i labelled (j, k) AND the edge of cell j labelled (i, −k), whose endpoints translated by
//     k W e_y coincide with cell i's (reversed) to 1e-10·d̄ (same reason as 1). The normal points from i to the
//     image of j. Every cell has neighbours.
//  4. The Lloyd energy decreases monotonically and the final CVT is converged (RMS |c − z| < tol·d̄), as on the
//     rectangle (Du, Faber & Gunzburger 1999 §2.3).
//  5. Uneven front: the front profile is W-periodic, a(y + W) = a(y) to round-off (1e-12·A), and the seam
//     faces still match.
//  6. Deterministic (same parameters → same result bit for bit); a strip narrower than 2 d̄ is refused.
// These checks fail if a seam cell is clipped by the strip's edge (1 or 2), if an image's neighbour index or
// shift is wrong (3), or if the images were not in the Lloyd centroids (4 fails to converge / 1 fails).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "common/tolerance.hpp"
#include "core/error.hpp"
#include "geometry/floe_tessellation.hpp"

using namespace ridgedem;
using namespace ridgedem::geometry;
using verify::kAccumulated;

namespace {

FloeTessellationParams strip(std::uint64_t seed = 5) {
  FloeTessellationParams p;
  const double h = 0.095;
  p.length = 3.0;
  p.width = 1.5;
  p.mean_size = 1.5 * h;
  p.z_bottom = -0.93 * h;
  p.z_top = 0.07 * h;
  p.seed = seed;
  p.lloyd_max_iter = 400;
  p.lloyd_relaxation = 1.8;
  p.periodic_y = true;
  return p;
}

// Index of the edge of `c` whose neighbour is (j, shift), or −1.
int edge_to(const FloeCell& c, int j, int shift) {
  for (std::size_t k = 0; k < c.edge_neighbour.size(); ++k)
    if (c.edge_neighbour[k] == j && c.edge_shift[k] == shift) return static_cast<int>(k);
  return -1;
}

void check_voronoi_and_seams(const FloeTessellation& t) {
  const double W = t.params.width, d = t.params.mean_size;
  const double tol = 1e-10 * d;
  const int n = static_cast<int>(t.cells.size());
  // 1. Voronoi property by brute force over all generator images.
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const Vec2 zi = t.cells[i].generator;
    for (const Vec2& v : t.cells[i].polygon) {
      const double di = (v - zi).norm();
      for (int j = 0; j < n; ++j)
        for (int k = -1; k <= 1; ++k) {
          if (j == i && k == 0) continue;
          const Vec2 zj = t.cells[j].generator + Vec2(0.0, k * W);
          worst = std::max(worst, di - (v - zj).norm());
        }
    }
  }
  INFO("largest excess distance of a cell vertex to its own generator [m]: " << worst);
  CHECK(worst <= tol);
  // 3. Every listed face appears on both sides with opposite shifts, endpoints coincide after the shift.
  std::vector<int> faces_of(n, 0);
  int seam = 0;
  double mismatch = 0.0;
  for (const FloeFace& f : t.faces) {
    ++faces_of[f.i];
    ++faces_of[f.j];
    seam += f.shift != 0;
    const FloeCell& ci = t.cells[f.i];
    const FloeCell& cj = t.cells[f.j];
    const int ki = edge_to(ci, f.j, f.shift), kj = edge_to(cj, f.i, -f.shift);
    REQUIRE(ki >= 0);
    REQUIRE(kj >= 0);
    const Vec2 a = ci.polygon[ki], b = ci.polygon[(ki + 1) % ci.polygon.size()];
    const Vec2 s(0.0, f.shift * W);
    const Vec2 a2 = cj.polygon[(kj + 1) % cj.polygon.size()] + s, b2 = cj.polygon[kj] + s;
    mismatch = std::max({mismatch, (a - a2).norm(), (b - b2).norm()});
    // Normal from i towards j's image.
    const Vec2 dir = t.cells[f.j].centroid + s - t.cells[f.i].centroid;
    CHECK(f.normal.head<2>().dot(dir) > 0.0);
  }
  INFO("largest mismatch of a shared edge's endpoints across the two cells [m]: " << mismatch);
  CHECK(mismatch <= tol);
  CHECK(seam >= static_cast<int>(t.params.length / d));  // two seams ... at least L/d̄ faces in total
  for (int i = 0; i < n; ++i) CHECK(faces_of[i] > 0);
  // 2. No edge on y = 0 or y = W: boundary edges (neighbour −1) are on the rear (x = 0) or beyond the front.
  for (const FloeCell& c : t.cells)
    for (std::size_t k = 0; k < c.polygon.size(); ++k) {
      if (c.edge_neighbour[k] >= 0) continue;
      const Vec2 a = c.polygon[k], b = c.polygon[(k + 1) % c.polygon.size()];
      if (!t.params.uneven_front) {
        CHECK(std::abs(a.x() - b.x()) < 1e-9 * d);  // a rear/front (x = const) side
      } else {  // or an edge towards a removed cell beyond the front, but never a piece of y = 0 or y = W
        const bool on_seam = std::abs(a.y() - b.y()) < 1e-9 * d &&
                             (std::abs(a.y()) < 1e-9 * d || std::abs(a.y() - W) < 1e-9 * d);
        CHECK(!on_seam);
      }
    }
}

}  // namespace

TEST_CASE("periodic tessellation: whole Voronoi cells of the periodic generators, exact tiling, seam faces",
          "[geometry][tessellation][periodic]") {
  const FloeTessellationParams p = strip();
  const FloeTessellation t = tessellate_floe(p);
  const int n = static_cast<int>(t.cells.size());
  REQUIRE(n > 100);
  double area = 0.0;
  for (const auto& c : t.cells) area += c.area;
  INFO("cells " << n << ", faces " << t.faces.size());
  CHECK(verify::rel_diff(area, p.length * p.width) < kAccumulated);
  check_voronoi_and_seams(t);
  // Some cells really straddle the seam (positions are not wrapped).
  int straddle = 0;
  for (const auto& c : t.cells) {
    double lo = 1e300, hi = -1e300;
    for (const Vec2& v : c.polygon) { lo = std::min(lo, v.y()); hi = std::max(hi, v.y()); }
    straddle += lo < 0.0 || hi > p.width;
  }
  CHECK(straddle > 0);
  // 4. Lloyd.
  CHECK(t.stats.converged);
  for (std::size_t k = 1; k < t.stats.energy.size(); ++k) CHECK(t.stats.energy[k] < t.stats.energy[k - 1]);
  // Size: the realised mean neighbour distance (seam pairs included) is within 3 % of d̄ (no correction passes).
  CHECK(std::abs(t.stats.mean_neighbour_distance / p.mean_size - 1.0) < 0.03);
}

TEST_CASE("periodic tessellation with an uneven front: periodic profile, seam faces still match",
          "[geometry][tessellation][periodic]") {
  FloeTessellationParams p = strip(11);
  p.uneven_front = true;
  p.front_amplitude = 0.5 * p.mean_size;
  p.front_correlation = 3.0 * p.mean_size;
  const FloeTessellation t = tessellate_floe(p);
  REQUIRE(t.front.period == p.width);
  double worst = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const double y = -p.width + k * (3.0 * p.width / 200.0);
    worst = std::max(worst, std::abs(t.front(y + p.width) - t.front(y)));
  }
  CHECK(worst <= 1e-12 * p.front_amplitude);
  double amp = 0.0;
  for (int k = 0; k <= 200; ++k) amp = std::max(amp, std::abs(t.front(k * p.width / 200.0)));
  CHECK(amp > 0.2 * p.front_amplitude);  // the profile is not flat
  check_voronoi_and_seams(t);
}

TEST_CASE("periodic tessellation is deterministic and refuses a strip narrower than two cells",
          "[geometry][tessellation][periodic]") {
  const FloeTessellationParams p = strip(2);
  const FloeTessellation a = tessellate_floe(p), b = tessellate_floe(p);
  REQUIRE(a.cells.size() == b.cells.size());
  REQUIRE(a.faces.size() == b.faces.size());
  bool same = true;
  for (std::size_t i = 0; i < a.cells.size(); ++i) same = same && a.cells[i].polygon == b.cells[i].polygon;
  for (std::size_t f = 0; f < a.faces.size(); ++f)
    same = same && a.faces[f].i == b.faces[f].i && a.faces[f].j == b.faces[f].j &&
           a.faces[f].shift == b.faces[f].shift && a.faces[f].centroid == b.faces[f].centroid;
  CHECK(same);
  FloeTessellationParams narrow = p;
  narrow.width = 1.5 * p.mean_size;
  CHECK_THROWS_AS(tessellate_floe(narrow), InputError);
}
