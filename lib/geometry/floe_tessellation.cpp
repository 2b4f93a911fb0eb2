// ridgedem/geometry/floe_tessellation.cpp — Lloyd CVT on a rectangle, prisms and the shared-face list.
// Voronoi cells are built by Sutherland–Hodgman clipping (Sutherland & Hodgman 1974, CACM 17, 32–42) of the domain
// rectangle by the perpendicular bisectors of the Delaunay neighbours, in coordinates local to the generator
// (small magnitudes, so round-off is relative to d̄, not to the floe size). Each polygon edge remembers which
// bisector (neighbour) or domain side produced it, which gives the adjacency without matching geometry.
// Periodic along y: the points triangulated are the generators and their two images (index i + n: y + W,
// i + 2n: y − W); an edge label L >= 0 then names copy L / n of generator L mod n, converted after clipping into
// (neighbour, shift). The starting rectangle of cell i spans |y − z_i,y| <= W, whose y-sides (label kSeamBox)
// must be clipped away by the neighbours' bisectors (true whenever the strip holds more than a column of cells).
#include "geometry/floe_tessellation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "geometry/cgal/delaunay_2.hpp"

namespace ridgedem::geometry {

namespace {

// Round-off guard for the clip classification and for duplicate vertices, relative to d̄ (local coordinates are
// O(d̄), so double round-off is ~1e-16 d̄; genuine Voronoi edges are many orders longer).
constexpr double kClipEps = 1e-12;
// Prism capacity: 2n vertices ≤ kMaxVertices, n + 2 faces ≤ kMaxFaces, 6n face indices ≤ kMaxFaceIndices.
constexpr int kMaxSides = std::min({ConvexPolyhedron::kMaxVertices / 2, ConvexPolyhedron::kMaxFaces - 2,
                                    ConvexPolyhedron::kMaxFaceIndices / 6});
// Below this many cells a Lloyd step takes well under a millisecond and threads only add barrier cost.
constexpr int kParallelCells = 4096;
// Separate stream for the front profile so that the profile does not depend on how many generators were drawn.
constexpr std::uint64_t kProfileStream = 0x6a09e667f3bcc908ULL;
// Label of the y-sides of a periodic cell's starting rectangle (must not survive the clipping).
constexpr int kSeamBox = -2;

struct Cell2 {
  std::vector<Vec2> p, q;   // polygon in local coordinates (relative to the generator); q is scratch
  std::vector<int> lab, lq; // label of edge k (p_k → p_k+1): neighbour index, or −1 for the domain boundary
  std::vector<int> sh;      // periodic only: image shift of edge k's neighbour (its copy at y + sh·W)
  double area = 0.0;        // [m^2]
  Vec2 centroid_local = Vec2::Zero();
  double energy = 0.0;      // ∫ |x − z|² dA [m^4]
};

// Clips `c.p` by the half-plane n̂·x <= h (n̂ unit); the new edge gets label j.
void clip(Cell2& c, const Vec2& nhat, double h, int j, double eps) {
  const int m = static_cast<int>(c.p.size());
  c.q.clear();
  c.lq.clear();
  bool any_out = false;
  for (int k = 0; k < m; ++k) any_out |= nhat.dot(c.p[k]) - h > eps;
  if (!any_out) return;
  for (int k = 0; k < m; ++k) {
    const int k1 = (k + 1) % m;
    const double sa = nhat.dot(c.p[k]) - h, sb = nhat.dot(c.p[k1]) - h;
    const bool a_out = sa > eps, b_out = sb > eps, a_in = sa < -eps, b_in = sb < -eps;
    if (a_in && b_out) {
      c.q.push_back(c.p[k]);
      c.lq.push_back(c.lab[k]);
      c.q.push_back(c.p[k] + (sa / (sa - sb)) * (c.p[k1] - c.p[k]));
      c.lq.push_back(j);
    } else if (a_out && b_in) {
      c.q.push_back(c.p[k] + (sa / (sa - sb)) * (c.p[k1] - c.p[k]));
      c.lq.push_back(c.lab[k]);
    } else if (!a_out) {  // a inside or on the line
      c.q.push_back(c.p[k]);
      c.lq.push_back(b_out ? j : c.lab[k]);
    }
  }
  std::swap(c.p, c.q);
  std::swap(c.lab, c.lq);
}

void voronoi_cell(int i, const std::vector<Vec2>& z, const cgal::DelaunayGraph& g, double lx, double w,
                  double dbar, bool periodic, Cell2& c) {
  const Vec2 zi = z[i];
  if (!periodic) {
    c.p.assign({Vec2(-zi.x(), -zi.y()), Vec2(lx - zi.x(), -zi.y()), Vec2(lx - zi.x(), w - zi.y()),
                Vec2(-zi.x(), w - zi.y())});
    c.lab.assign({-1, -1, -1, -1});
  } else {  // the strip around the generator, one period each way; rear/front sides keep label −1
    c.p.assign({Vec2(-zi.x(), -w), Vec2(lx - zi.x(), -w), Vec2(lx - zi.x(), w), Vec2(-zi.x(), w)});
    c.lab.assign({kSeamBox, -1, kSeamBox, -1});
  }
  const double eps = kClipEps * dbar;
  for (int k = g.offset[i]; k < g.offset[i + 1]; ++k) {
    const int j = g.neighbour[k];
    const Vec2 n = z[j] - zi;
    const double len = n.norm();
    clip(c, n / len, 0.5 * len, j, eps);
  }
  // Drop round-off duplicates; the surviving vertex takes the label of the edge that continues.
  c.q.clear();
  c.lq.clear();
  const int m = static_cast<int>(c.p.size());
  for (int k = 0; k < m; ++k) {
    if (!c.q.empty() && (c.p[k] - c.q.back()).norm() < eps) {
      c.lq.back() = c.lab[k];
      continue;
    }
    c.q.push_back(c.p[k]);
    c.lq.push_back(c.lab[k]);
  }
  if (c.q.size() > 1 && (c.q.front() - c.q.back()).norm() < eps) {
    c.q.pop_back();
    c.lq.pop_back();  // the last vertex's edge (to the duplicate of q0) is a round-off sliver
  }
  std::swap(c.p, c.q);
  std::swap(c.lab, c.lq);
  // Area, centroid and second moment about the generator by the fan from the local origin.
  double a2 = 0.0, e = 0.0;
  Vec2 mom = Vec2::Zero();
  const int n = static_cast<int>(c.p.size());
  for (int k = 0; k < n; ++k) {
    const Vec2& a = c.p[k];
    const Vec2& b = c.p[(k + 1) % n];
    const double cr = a.x() * b.y() - a.y() * b.x();
    a2 += cr;
    mom += cr * (a + b);
    e += cr * (a.squaredNorm() + a.dot(b) + b.squaredNorm());
  }
  c.area = 0.5 * a2;
  c.centroid_local = mom / (3.0 * a2);
  c.energy = e / 12.0;
}

struct LloydResult {
  std::vector<Vec2> z;
  cgal::DelaunayGraph graph;
  std::vector<Cell2> cells;
  std::vector<double> energy, rms;
  int iterations = 0;
  int rejected = 0;
  bool converged = false;
};

// `z` holds the n generators (non-periodic) or the generators and their two images (periodic, 3n points).
void compute_cells(const std::vector<Vec2>& z, int n, const cgal::DelaunayGraph& g, double lx, double w, double dbar,
                   bool periodic, std::vector<Cell2>& cells) {
  cells.resize(n);
  bool seam_box_left = false;
#pragma omp parallel for schedule(static) reduction(|| : seam_box_left) if (n >= kParallelCells)
  for (int i = 0; i < n; ++i) {
    Cell2& c = cells[i];
    voronoi_cell(i, z, g, lx, w, dbar, periodic, c);
    if (!periodic) continue;
    const int m = static_cast<int>(c.lab.size());
    c.sh.assign(m, 0);
    for (int k = 0; k < m; ++k) {
      const int L = c.lab[k];
      if (L == kSeamBox) seam_box_left = true;
      if (L < 0) continue;
      const int copy = L / n;
      c.lab[k] = L - copy * n;
      c.sh[k] = copy == 1 ? 1 : (copy == 2 ? -1 : 0);
      if (c.lab[k] == i) seam_box_left = true;  // a cell touching its own image: the strip is too narrow
    }
  }
  if (seam_box_left)
    throw GeometryError("floe tessellation: periodic_y needs a strip several cells wide (a cell spans the period)");
}

// Periodic: the generators followed by their images at y + W and y − W.
void periodic_points(const std::vector<Vec2>& z, double w, std::vector<Vec2>& out) {
  const std::size_t n = z.size();
  out.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = z[i];
    out[i + n] = Vec2(z[i].x(), z[i].y() + w);
    out[i + 2 * n] = Vec2(z[i].x(), z[i].y() - w);
  }
}

// Periodic: brings a generator's y back into [0, W).
inline void wrap_y(Vec2& z, double w) {
  if (z.y() < 0.0) z.y() += w;
  else if (z.y() >= w) z.y() -= w;
  if (z.y() >= w || z.y() < 0.0) z.y() = 0.0;  // round-off of y + w at y = −tiny
}

LloydResult lloyd(int n, double lx, double w, const FloeTessellationParams& P, Rng& rng) {
  LloydResult r;
  r.z.resize(n);
  for (auto& zi : r.z) {
    const double x = rng.uniform(0.0, lx);
    zi = Vec2(x, rng.uniform(0.0, w));
  }
  const double dbar = P.mean_size;
  const double omega = P.lloyd_relaxation;
  std::vector<Vec2> z_prev, step_prev;  // last accepted generators and their centroid offsets (for a rejected step)
  bool relaxed = false;                 // the step that produced r.z used omega > 1
  const bool periodic = P.periodic_y;
  std::vector<Vec2> zz;                 // periodic: generators and images
  for (int it = 0;; ++it) {
    if (!periodic) {
      r.graph = cgal::delaunay_graph(r.z);
      compute_cells(r.z, n, r.graph, lx, w, dbar, false, r.cells);
    } else {
      periodic_points(r.z, w, zz);
      r.graph = cgal::delaunay_graph(zz);
      compute_cells(zz, n, r.graph, lx, w, dbar, true, r.cells);
    }
    double e = 0.0, m2 = 0.0;
    for (int i = 0; i < n; ++i) e += r.cells[i].energy;
    if (relaxed && !(e < r.energy.back())) {
      // The over-relaxed step did not lower the energy: redo it as a plain Lloyd step (which always does).
      for (int i = 0; i < n; ++i) r.z[i] = z_prev[i] + step_prev[i];
      if (periodic)
        for (int i = 0; i < n; ++i) wrap_y(r.z[i], w);
      relaxed = false;
      ++r.rejected;
      --it;
      continue;
    }
    for (int i = 0; i < n; ++i) m2 += r.cells[i].centroid_local.squaredNorm();
    const double rms = std::sqrt(m2 / n);
    r.energy.push_back(e);
    r.rms.push_back(rms);
    r.iterations = it;
    r.converged = rms < P.lloyd_tol * dbar;
    if (r.converged || it >= P.lloyd_max_iter) break;
    relaxed = omega != 1.0;
    if (relaxed) {
      z_prev = r.z;
      step_prev.resize(n);
      for (int i = 0; i < n; ++i) step_prev[i] = r.cells[i].centroid_local;
    }
    for (int i = 0; i < n; ++i) r.z[i] += omega * r.cells[i].centroid_local;
    if (periodic)
      for (int i = 0; i < n; ++i) wrap_y(r.z[i], w);
  }
  return r;
}

// Mean centroid distance over Delaunay pairs sharing an edge of at least the sliver width (all cells).
double mean_neighbour_distance(const LloydResult& r, double min_width, double w) {
  double sum = 0.0;
  long count = 0;
  const int n = static_cast<int>(r.z.size());
  for (int i = 0; i < n; ++i) {
    const Cell2& c = r.cells[i];
    const int m = static_cast<int>(c.p.size());
    for (int k = 0; k < m; ++k) {
      const int j = c.lab[k];
      if (j <= i || (c.p[(k + 1) % m] - c.p[k]).norm() < min_width) continue;
      if (c.sh.empty()) {
        sum += ((r.z[j] + r.cells[j].centroid_local) - (r.z[i] + c.centroid_local)).norm();
      } else {  // periodic: also the pairs across the seam (j < i from this side is counted from j's side)
        Vec2 cj = r.z[j] + r.cells[j].centroid_local;
        cj.y() += c.sh[k] * w;
        sum += (cj - (r.z[i] + c.centroid_local)).norm();
      }
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

void require(bool ok, const std::string& key, double value, const std::string& reason) {
  if (!ok) throw InputError("floe_tessellation." + key, std::to_string(value), reason);
}

}  // namespace

double FrontProfile::operator()(double y) const {
  if (nodes.size() < 2 || !(spacing > 0.0)) return 0.0;
  if (period > 0.0) y -= period * std::floor((y - y0) / period);  // into [y0, y0 + period)
  const double t = (y - y0) / spacing;
  const int last = static_cast<int>(nodes.size()) - 2;
  const int k = std::clamp(static_cast<int>(std::floor(t)), 0, last);
  const double f = std::clamp(t - k, 0.0, 1.0);
  const double s = f * f * (3.0 - 2.0 * f);
  return amplitude * (nodes[k] * (1.0 - s) + nodes[k + 1] * s);
}

FloeTessellation tessellate_floe(const FloeTessellationParams& P) {
  require(P.length > 0.0, "length", P.length, "must be positive [m]");
  require(P.width > 0.0, "width", P.width, "must be positive [m]");
  require(P.mean_size > 0.0, "mean_size", P.mean_size, "must be positive [m]");
  require(P.z_top > P.z_bottom, "z_top", P.z_top, "must exceed z_bottom");
  require(P.lloyd_tol > 0.0, "lloyd_tol", P.lloyd_tol, "must be positive");
  require(P.lloyd_max_iter >= 0, "lloyd_max_iter", P.lloyd_max_iter, "must be >= 0");
  require(P.lloyd_relaxation >= 1.0 && P.lloyd_relaxation < 2.0, "lloyd_relaxation", P.lloyd_relaxation,
          "must lie in [1, 2)");
  require(P.size_passes >= 0, "size_passes", P.size_passes, "must be >= 0");
  require(P.sliver_rel >= 0.0, "sliver_rel", P.sliver_rel, "must be >= 0");
  if (P.periodic_y)
    require(P.width >= 2.0 * P.mean_size, "width", P.width, "periodic_y needs a width of at least 2 mean_size");
  const double dbar = P.mean_size;
  if (P.uneven_front) {
    require(P.front_margin > 1.0, "front_margin", P.front_margin, "must exceed 1 (units of mean_size)");
    require(P.front_amplitude >= 0.0 && P.front_amplitude <= (P.front_margin - 1.0) * dbar, "front_amplitude",
            P.front_amplitude, "must lie in [0, (front_margin - 1)·mean_size] so kept cells stay off the far edge");
    require(P.front_correlation > 0.0, "front_correlation", P.front_correlation, "must be positive [m]");
  }

  FloeTessellation out;
  out.params = P;
  const double lx = P.uneven_front ? P.length + P.front_margin * dbar : P.length;
  const double w = P.width;
  const double h = P.z_top - P.z_bottom;
  const double min_width = P.sliver_rel * dbar;

  // Front profile first, from its own stream.
  if (P.uneven_front && !P.periodic_y) {
    Rng prng(P.seed ^ kProfileStream);
    out.front.amplitude = P.front_amplitude;
    out.front.spacing = P.front_correlation;
    out.front.y0 = -prng.uniform(0.0, P.front_correlation);
    const int nodes = static_cast<int>(std::ceil(w / P.front_correlation)) + 2;
    for (int k = 0; k < nodes; ++k) out.front.nodes.push_back(prng.uniform(-1.0, 1.0));
  } else if (P.uneven_front) {
    // W-periodic profile: m nodes per period (spacing W/m closest to the correlation length), closed by a copy
    // of the first node, so a(y + W) = a(y) with continuous slope across the seam.
    Rng prng(P.seed ^ kProfileStream);
    const int m = std::max(2, static_cast<int>(std::lround(w / P.front_correlation)));
    out.front.amplitude = P.front_amplitude;
    out.front.spacing = w / m;
    out.front.period = w;
    out.front.y0 = -prng.uniform(0.0, out.front.spacing);
    for (int k = 0; k < m; ++k) out.front.nodes.push_back(prng.uniform(-1.0, 1.0));
    out.front.nodes.push_back(out.front.nodes.front());
  }

  // Lloyd, with optional rescaling passes of N.
  Rng rng(P.seed);
  double n_real = lx * w / (0.5 * std::sqrt(3.0) * dbar * dbar);
  LloydResult r;
  for (int pass = 0;; ++pass) {
    const int n = std::max(1, static_cast<int>(std::lround(n_real)));
    r = lloyd(n, lx, w, P, rng);
    out.stats.size_passes = pass;
    if (pass >= P.size_passes) break;
    const double d = mean_neighbour_distance(r, min_width, w);
    if (!(d > 0.0) || std::abs(d / dbar - 1.0) <= P.size_tolerance) break;
    n_real = n * (d / dbar) * (d / dbar);
  }
  const int n = static_cast<int>(r.z.size());

  // Which cells are kept (uneven front), then drop cells left without any non-sliver neighbour.
  std::vector<char> keep(n, 1);
  if (P.uneven_front)
    for (int i = 0; i < n; ++i) keep[i] = r.z[i].x() < P.length + out.front(r.z[i].y());
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      const Cell2& c = r.cells[i];
      const int m = static_cast<int>(c.p.size());
      bool bonded = n == 1;
      for (int k = 0; k < m && !bonded; ++k)
        bonded = c.lab[k] >= 0 && keep[c.lab[k]] && (c.p[(k + 1) % m] - c.p[k]).norm() >= min_width;
      if (!bonded) {
        keep[i] = 0;
        ++out.stats.isolated_dropped;
        changed = true;
      }
    }
  }
  // Cell ids follow the floe along x: slabs one d̄ wide, each taken along y, alternately up and down (a
  // boustrophedon). Neighbours then have nearby ids, so a block of ids is a stretch of the floe: the integrator's
  // per-thread runs (core/particle_owners.hpp) share only a slab's worth of beams, and each loop over particles
  // reads its neighbours from cache. The generators come out of Lloyd's iteration in random order.
  std::vector<int> order;
  order.reserve(n);
  for (int i = 0; i < n; ++i)
    if (keep[i]) order.push_back(i);
  {
    std::vector<long> slab(n, 0);
    for (const int i : order) slab[i] = std::lround(std::floor(r.z[i].x() / dbar));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      if (slab[a] != slab[b]) return slab[a] < slab[b];
      return (slab[a] % 2 == 0) ? r.z[a].y() < r.z[b].y() : r.z[a].y() > r.z[b].y();
    });
  }
  std::vector<int> id(n, -1);
  int kept = 0;
  for (const int i : order) id[i] = kept++;

  out.cells.resize(kept);
  for (int i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    const Cell2& c = r.cells[i];
    FloeCell& fc = out.cells[id[i]];
    const int m = static_cast<int>(c.p.size());
    if (m > kMaxSides)
      throw GeometryError("floe cell " + std::to_string(id[i]) + " has " + std::to_string(m) +
                          " sides; a prism holds at most " + std::to_string(kMaxSides));
    fc.generator = r.z[i];
    fc.centroid = r.z[i] + c.centroid_local;
    fc.area = c.area;
    fc.polygon.resize(m);
    fc.edge_neighbour.resize(m);
    fc.edge_shift.assign(m, 0);
    for (int k = 0; k < m; ++k) {
      fc.polygon[k] = r.z[i] + c.p[k];
      fc.edge_neighbour[k] = c.lab[k] >= 0 ? id[c.lab[k]] : -1;
      if (!c.sh.empty() && fc.edge_neighbour[k] >= 0) fc.edge_shift[k] = c.sh[k];
      if (P.uneven_front && fc.polygon[k].x() >= lx - kClipEps * dbar)
        throw InputError("floe_tessellation.front_amplitude", std::to_string(P.front_amplitude),
                         "a kept cell reaches the end of the generation domain; lower it or raise front_margin");
    }
    fc.shape = ConvexPolyhedron::prism(fc.polygon, P.z_bottom, P.z_top);
  }

  // Shared faces, from the lower-id side.
  const double zc = 0.5 * (P.z_bottom + P.z_top);
  double dsum = 0.0, gsum = 0.0;
  for (int i = 0; i < kept; ++i) {
    const FloeCell& c = out.cells[i];
    const int m = static_cast<int>(c.polygon.size());
    for (int k = 0; k < m; ++k) {
      const int j = c.edge_neighbour[k];
      if (j <= i) continue;
      const int shift = c.edge_shift[k];
      const Vec2 a = c.polygon[k], b = c.polygon[(k + 1) % m];
      const double len = (b - a).norm();
      if (len < min_width) {
        ++out.stats.slivers_dropped;
        continue;
      }
      FloeFace f;
      f.i = i;
      f.j = j;
      f.width = len;
      f.area = len * h;
      const Vec2 mid = 0.5 * (a + b);
      f.centroid = Vec3(mid.x(), mid.y(), zc);
      f.normal = Vec3((b.y() - a.y()) / len, -(b.x() - a.x()) / len, 0.0);  // outward of a CCW polygon
      f.shift = shift;
      out.faces.push_back(f);
      if (shift == 0) {
        dsum += (out.cells[j].centroid - c.centroid).norm();
        gsum += (out.cells[j].generator - c.generator).norm();
      } else {
        const Vec2 t(0.0, shift * w);
        dsum += (out.cells[j].centroid + t - c.centroid).norm();
        gsum += (out.cells[j].generator + t - c.generator).norm();
      }
    }
  }
  std::sort(out.faces.begin(), out.faces.end(),
            [](const FloeFace& a, const FloeFace& b) {
              return a.i != b.i ? a.i < b.i : (a.j != b.j ? a.j < b.j : a.shift < b.shift);
            });

  FloeTessellationStats& s = out.stats;
  s.cells = kept;
  s.generators = n;
  s.mean_neighbour_distance = out.faces.empty() ? 0.0 : dsum / out.faces.size();
  s.mean_generator_distance = out.faces.empty() ? 0.0 : gsum / out.faces.size();
  s.lloyd_iterations = r.iterations;
  s.lloyd_rejected = r.rejected;
  s.converged = r.converged;
  s.energy = std::move(r.energy);
  s.rms_move = std::move(r.rms);
  return out;
}

}  // namespace ridgedem::geometry
