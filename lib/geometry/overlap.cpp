// ridgedem/geometry/overlap.cpp — intersection of two posed convex polyhedra (model.md §4.2–4.4).
//
// Algorithm: A is clipped successively by the half-spaces of B's faces. The working polyhedron is a small
// indexed mesh (vertices + face loops, fixed-size stack buffers) whose faces remember their plane: a piece of
// one of A's faces, a cap on one of B's planes, or a face of A lying in a plane of B with the same outward
// normal ("both"). Per plane, every vertex distance is computed once and the vertex is classified once
// (out / on / in, with a tolerance relative to the pair's size and distance from the origin); each face is
// clipped (Sutherland & Hodgman 1974) with intersection vertices shared through their edge; the cap is the
// loop of the on-plane edges of the kept faces, chained (or, should the chain be inconsistent in a
// tolerance-level degeneracy, the on-plane vertices ordered by angle about their mean).
// Integration: each face of I is a planar polygon on a known plane (n_f, through its vertices), so with the
// fan apex r0 (the vertex mean of I) the pyramid over face f has volume A_f h_f / 3 and first moment
// (3/4) V_f c_f about r0 (h_f = n_f·(x_f − r0)); S and the moments (model.md §4.2, §4.3) come from the
// faces' vector areas A_f n_f and first moments A_f c_f.
//
// Early outs: the temporal-coherence hint (last separating face), the AABB test, and the separating-plane
// test on B's face normals, which comes for free with the first distance table. A pair separated only by an
// A face or an edge–edge direction is found empty by the clipping; the A face that separates (if any) is
// then stored in the hint so the next call rejects at once.
//
// Accuracy: everything is computed relative to a local origin on a coarse binary grid near the pair, so the
// shift is exact; B's planes are re-anchored at one of their own vertices in that frame. Planes that keep
// every vertex of A are skipped; the others are applied deepest first, so later planes see a small mesh.
#include "geometry/overlap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "geometry/exact_shift.hpp"

namespace ridgedem::geometry {

namespace {

constexpr double kOnPlaneUlps = 32.0;  // on-plane tolerance / (round-off × (size + |coordinates|))
constexpr int kMaxPlanes = 2 * ConvexPolyhedron::kMaxFaces;

// The intersection of two polyhedra with at most kMaxFaces faces each has at most 2·kMaxFaces faces and
// (Euler, simple vertices) 4·kMaxFaces − 4 vertices and 12·kMaxFaces − 12 face-vertex entries.
struct ClipMesh {
  static constexpr int kMaxV = 4 * ConvexPolyhedron::kMaxFaces;
  static constexpr int kMaxF = 2 * ConvexPolyhedron::kMaxFaces + 2;
  static constexpr int kMaxIdx = 12 * ConvexPolyhedron::kMaxFaces;
  int nv = 0, nf = 0;
  std::array<Vec3, kMaxV> v;
  std::array<std::uint16_t, kMaxF + 1> fbeg;
  std::array<std::uint8_t, kMaxIdx> idx;
  std::array<std::uint8_t, kMaxF> plane;  ///< A faces 0..nA−1, B planes nA..
  std::array<std::uint8_t, kMaxF> both;   ///< 1: A face lying in a B plane with the same outward normal
};
static_assert(ClipMesh::kMaxV <= 256 && kMaxPlanes <= 256, "indices are stored as uint8");

enum class ClipResult { kNoCut, kCut, kEmpty, kOverflow };


// Pseudo-angle of (x, y) in [0, 4), monotone in the true angle.
inline double pseudo_angle(double x, double y) {
  const double l = std::abs(x) + std::abs(y);
  if (!(l > 0.0)) return 0.0;
  const double r = x / l;
  return y >= 0.0 ? 1.0 - r : 3.0 + r;
}

// Orders the cap points counter-clockwise about n by angle around their mean (fallback for degeneracies).
void sort_cap_by_angle(const ClipMesh& m, const Vec3& n, std::uint8_t* cap, int nc) {
  Vec3 c = Vec3::Zero();
  for (int k = 0; k < nc; ++k) c += m.v[cap[k]];
  c /= nc;
  int ax = 0;
  if (std::abs(n.y()) < std::abs(n[ax])) ax = 1;
  if (std::abs(n.z()) < std::abs(n[ax])) ax = 2;
  const Vec3 u = n.cross(Vec3::Unit(ax)).normalized();
  const Vec3 t = n.cross(u);  // (u, t, n) right-handed
  std::array<double, ClipMesh::kMaxV> ang;
  for (int k = 0; k < nc; ++k) {
    const Vec3 r = m.v[cap[k]] - c;
    ang[k] = pseudo_angle(r.dot(u), r.dot(t));
  }
  for (int k = 1; k < nc; ++k) {  // insertion sort (a handful of points)
    const double a = ang[k];
    const std::uint8_t id = cap[k];
    int j = k - 1;
    while (j >= 0 && ang[j] > a) {
      ang[j + 1] = ang[j];
      cap[j + 1] = cap[j];
      --j;
    }
    ang[j + 1] = a;
    cap[j + 1] = id;
  }
}

// Scalar on purpose: the loops run a handful of iterations, where GCC's vectorised versions only add overhead.
#if defined(__GNUC__) && !defined(__clang__)
#define RIDGEDEM_SCALAR_LOOPS __attribute__((optimize("no-tree-vectorize")))
#else
#define RIDGEDEM_SCALAR_LOOPS
#endif

// Clips `in` by the half-space of plane `pl` (normal n) given the vertex distances s (signed, outward) and
// writes `out`.
RIDGEDEM_SCALAR_LOOPS ClipResult clip_mesh(const ClipMesh& in, const double* s, double eps, const Vec3& n, int pl,
                                           ClipMesh& out) {
  // Class of every vertex, once: +1 outside, 0 on the plane, −1 inside; code = the same as a bit (4, 2, 1).
  std::array<signed char, ClipMesh::kMaxV> cls;
  std::array<std::uint8_t, ClipMesh::kMaxV> code;
  int npos = 0, nneg = 0;
  for (int i = 0; i < in.nv; ++i) {
    const int c = (s[i] > eps) - (s[i] < -eps);
    cls[i] = static_cast<signed char>(c);
    code[i] = static_cast<std::uint8_t>(1u << (c + 1));
    npos += c > 0;
    nneg += c < 0;
  }
  if (npos == 0) return ClipResult::kNoCut;
  if (nneg == 0) return ClipResult::kEmpty;

  std::array<std::uint8_t, ClipMesh::kMaxV> map;
  std::array<std::int16_t, ClipMesh::kMaxV> x_head, x_next;  // crossings listed per outside vertex
  std::array<std::uint8_t, ClipMesh::kMaxV> x_in, x_new;
  std::array<bool, ClipMesh::kMaxV> in_cap;
  std::array<std::int16_t, ClipMesh::kMaxV> cap_next;  // chained cap: on-plane vertex → next one
  out.nv = 0;
  for (int i = 0; i < in.nv; ++i) {
    if (cls[i] <= 0) {
      map[i] = static_cast<std::uint8_t>(out.nv);
      in_cap[out.nv] = false;
      cap_next[out.nv] = -1;
      out.v[out.nv++] = in.v[i];
    } else {
      x_head[i] = -1;
    }
  }
  int nx = 0, n_cap_edges = 0;
  bool chain_ok = true;
  out.nf = 0;
  int w = 0;
  // Each on-plane edge p → q of a kept face is the edge q → p of the cap.
  auto cap_edge = [&](int p, int q) {
    chain_ok &= cap_next[q] < 0;
    cap_next[q] = static_cast<std::int16_t>(p);
    in_cap[p] = in_cap[q] = true;
    ++n_cap_edges;
  };
  for (int f = 0; f < in.nf; ++f) {
    const int b = in.fbeg[f], m = in.fbeg[f + 1] - b;
    if (w + 2 * m > ClipMesh::kMaxIdx) return ClipResult::kOverflow;  // a face gains at most one vertex
    unsigned any = 0;
    for (int k = 0; k < m; ++k) any |= code[in.idx[b + k]];
    // A face survives iff it has a vertex strictly inside; faces lying in the plane are replaced by the cap.
    if (!(any & 1u)) continue;
    if (any == 1u) {  // every vertex strictly inside (the common case): copied whole, no cap edge
      for (int k = 0; k < m; ++k) out.idx[w + k] = map[in.idx[b + k]];
      out.fbeg[out.nf] = static_cast<std::uint16_t>(w);
      out.plane[out.nf] = in.plane[f];
      out.both[out.nf++] = in.both[f];
      w += m;
      continue;
    }
    const int start = w;
    int first = 0, prev = 0;
    bool first_on = false, prev_on = false;
    auto emit = [&](int v, bool v_on) {
      if (w == start) {
        first = v;
        first_on = v_on;
      } else if (v_on && prev_on) {
        cap_edge(prev, v);
      }
      out.idx[w++] = static_cast<std::uint8_t>(v);
      prev = v;
      prev_on = v_on;
    };
    if (!(any & 4u)) {  // nothing outside: the face is kept whole
      for (int k = 0; k < m; ++k) {
        const int i = in.idx[b + k];
        emit(map[i], cls[i] == 0);
      }
    } else {  // Sutherland–Hodgman over the edges p → q
      int p = in.idx[b + m - 1], cp = cls[p];
      for (int k = 0; k < m; ++k) {
        const int q = in.idx[b + k], cq = cls[q];
        if (cp * cq < 0) {
          const int vi = cp < 0 ? p : q, vo = cp < 0 ? q : p;
          int e = x_head[vo];
          while (e >= 0 && x_in[e] != vi) e = x_next[e];
          if (e < 0) {
            if (out.nv >= ClipMesh::kMaxV) return ClipResult::kOverflow;
            const double t = s[vi] / (s[vi] - s[vo]);  // s[vi] < −eps < eps < s[vo]: t in (0, 1)
            e = nx++;
            x_in[e] = static_cast<std::uint8_t>(vi);
            x_new[e] = static_cast<std::uint8_t>(out.nv);
            x_next[e] = x_head[vo];
            x_head[vo] = static_cast<std::int16_t>(e);
            in_cap[out.nv] = false;
            cap_next[out.nv] = -1;
            out.v[out.nv++] = in.v[vi] + t * (in.v[vo] - in.v[vi]);
          }
          emit(x_new[e], true);
        }
        if (cq <= 0) emit(map[q], cq == 0);
        p = q;
        cp = cq;
      }
    }
    if (w - start < 3) {  // cannot happen with a vertex inside; kept as a guard
      w = start;
      continue;
    }
    if (prev_on && first_on) cap_edge(prev, first);
    out.fbeg[out.nf] = static_cast<std::uint16_t>(start);
    out.plane[out.nf] = in.plane[f];
    out.both[out.nf++] = in.both[f];
  }

  // Cap, counter-clockwise about n (the outward normal of the kept part).
  if (n_cap_edges >= 3) {
    if (out.nf >= ClipMesh::kMaxF || w + std::min(out.nv, 2 * n_cap_edges) > ClipMesh::kMaxIdx)
      return ClipResult::kOverflow;
    std::uint8_t* cap = &out.idx[w];
    int nc = 0;
    if (chain_ok) {
      int first = -1;
      for (int v = 0; v < out.nv && first < 0; ++v)
        if (cap_next[v] >= 0) first = v;
      int v = first;
      do {
        cap[nc++] = static_cast<std::uint8_t>(v);
        v = cap_next[v];
      } while (v >= 0 && v != first && nc < n_cap_edges);
      chain_ok = v == first && nc == n_cap_edges;
    }
    if (!chain_ok) {
      nc = 0;
      for (int v = 0; v < out.nv; ++v)
        if (in_cap[v]) cap[nc++] = static_cast<std::uint8_t>(v);
      sort_cap_by_angle(out, n, cap, nc);
    }
    out.fbeg[out.nf] = static_cast<std::uint16_t>(w);
    out.plane[out.nf] = static_cast<std::uint8_t>(pl);
    out.both[out.nf++] = 0;
    w += nc;
  }
  out.fbeg[out.nf] = static_cast<std::uint16_t>(w);
  return out.nf >= 4 ? ClipResult::kCut : ClipResult::kEmpty;
}

// True if every vertex of q lies on or outside plane (n, d): s >= 0 (world coordinates, no tolerance:
// exact touching counts as separated, V = 0 there).
bool separates(const Vec3& n, double d, const ConvexPolyhedron& q) {
  for (int i = 0; i < q.num_vertices(); ++i)
    if (n.dot(q.vertex(i)) - d < 0.0) return false;
  return true;
}

int find_separating_face(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  for (int f = 0; f < a.num_faces(); ++f)
    if (separates(a.normal(f), a.offset(f), b)) return f;
  for (int g = 0; g < b.num_faces(); ++g)
    if (separates(b.normal(g), b.offset(g), a)) return a.num_faces() + g;
  return -1;
}

}  // namespace

bool overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, Overlap& out, OverlapHint* hint) {
  out = Overlap{};
  const int nva = a.num_vertices(), nfa = a.num_faces(), nvb = b.num_vertices(), nfb = b.num_faces();
  if (nva < 4 || nvb < 4) return false;

  // 1. Temporal coherence: the plane that separated last time.
  if (hint && hint->separating_face >= 0) {
    const int f = hint->separating_face;
    if (f < nfa) {
      if (separates(a.normal(f), a.offset(f), b)) return false;
    } else if (f - nfa < nfb) {
      if (separates(b.normal(f - nfa), b.offset(f - nfa), a)) return false;
    }
  }

  // 2. AABBs (also give the local origin and the size scale).
  Vec3 loa = a.vertex(0), hia = loa, lob = b.vertex(0), hib = lob, suma = Vec3::Zero(), sumb = Vec3::Zero();
  for (int i = 0; i < nva; ++i) {
    const Vec3& p = a.vertex(i);
    loa = loa.cwiseMin(p);
    hia = hia.cwiseMax(p);
    suma += p;
  }
  for (int i = 0; i < nvb; ++i) {
    const Vec3& p = b.vertex(i);
    lob = lob.cwiseMin(p);
    hib = hib.cwiseMax(p);
    sumb += p;
  }
  if ((hia.array() < lob.array()).any() || (hib.array() < loa.array()).any()) {
    if (hint) hint->separating_face = -1;
    return false;
  }
  const double mag = std::max(std::max(loa.cwiseAbs().maxCoeff(), hia.cwiseAbs().maxCoeff()),
                              std::max(lob.cwiseAbs().maxCoeff(), hib.cwiseAbs().maxCoeff()));
  const double size = std::max((hia - loa).maxCoeff(), (hib - lob).maxCoeff());
  const double eps = kOnPlaneUlps * std::numeric_limits<double>::epsilon() * (size + mag);
  const Vec3 o = detail::exact_shift_origin(0.5 * (suma / nva + sumb / nvb), mag);

  // 3. Working mesh = A in the local frame (also as coordinate columns for the distance table). Its face
  // loops are copied only once the distance table has found no separating plane (step 5).
  ClipMesh m0, m1;
  alignas(16) std::array<double, ConvexPolyhedron::kMaxVertices> ax, ay, az;
  m0.nv = nva;
  for (int i = 0; i < nva; ++i) {
    m0.v[i] = a.vertex(i) - o;
    ax[i] = m0.v[i].x();
    ay[i] = m0.v[i].y();
    az[i] = m0.v[i].z();
  }
  for (int f = 0; f < nfa; ++f) m0.both[f] = 0;

  // 4. B's planes in the local frame, distance table against A's vertices, separation and coplanarity.
  std::array<Vec3, kMaxPlanes> nrm;  // every face plane of the pair: A's, then B's
  for (int f = 0; f < nfa; ++f) nrm[f] = a.normal(f);
  std::array<double, ConvexPolyhedron::kMaxFaces> db;
  std::array<std::array<double, ConvexPolyhedron::kMaxVertices>, 2> row;  // best cutting row + scratch
  std::array<std::uint8_t, ConvexPolyhedron::kMaxFaces> cut_plane, cut_depth;
  int ncut = 0, best = -1, best_row = 0;
  for (int g = 0; g < nfb; ++g) {
    const Vec3 n = b.normal(g);
    nrm[nfa + g] = n;
    db[g] = n.dot(b.vertex(b.face_vertex(g, 0)) - o);
    const int r = best >= 0 ? 1 - best_row : best_row;
    double* s = row[r].data();
    const double nx = n.x(), ny = n.y(), nz = n.z(), d = db[g];
    int npos = 0, nneg = 0, i0 = 0;
#if defined(__SSE2__)
    {  // two vertices per instruction; same operation order as the scalar tail, so the same bits
      const __m128d vx = _mm_set1_pd(nx), vy = _mm_set1_pd(ny), vz = _mm_set1_pd(nz), vd = _mm_set1_pd(d);
      const __m128d vpe = _mm_set1_pd(eps), vne = _mm_set1_pd(-eps);
      __m128i cp = _mm_setzero_si128(), cn = _mm_setzero_si128();
      for (; i0 + 2 <= nva; i0 += 2) {
        const __m128d si = _mm_sub_pd(
            _mm_add_pd(_mm_add_pd(_mm_mul_pd(vx, _mm_load_pd(&ax[i0])), _mm_mul_pd(vy, _mm_load_pd(&ay[i0]))),
                       _mm_mul_pd(vz, _mm_load_pd(&az[i0]))),
            vd);
        _mm_storeu_pd(s + i0, si);
        cp = _mm_sub_epi64(cp, _mm_castpd_si128(_mm_cmpgt_pd(si, vpe)));
        cn = _mm_sub_epi64(cn, _mm_castpd_si128(_mm_cmplt_pd(si, vne)));
      }
      npos = static_cast<int>(_mm_cvtsi128_si64(cp) + _mm_cvtsi128_si64(_mm_unpackhi_epi64(cp, cp)));
      nneg = static_cast<int>(_mm_cvtsi128_si64(cn) + _mm_cvtsi128_si64(_mm_unpackhi_epi64(cn, cn)));
    }
#endif
    for (int i = i0; i < nva; ++i) {
      s[i] = nx * ax[i] + ny * ay[i] + nz * az[i] - d;
      npos += s[i] > eps;
      nneg += s[i] < -eps;
    }
    if (nneg == 0) {  // A lies on or outside this plane of B
      if (hint) hint->separating_face = static_cast<std::int16_t>(nfa + g);
      return false;
    }
    if (npos == 0) {
      // Does not cut A. An A face in this plane with the same outward normal lies on both boundaries.
      if (nva - nneg >= 3) {
        for (int f = 0; f < nfa; ++f) {
          if (m0.both[f] || nrm[f].dot(n) <= 0.0) continue;
          bool all_on = true;
          for (int k = 0; k < a.face_size(f) && all_on; ++k) all_on = std::abs(s[a.face_vertex(f, k)]) <= eps;
          if (all_on) m0.both[f] = 1;
        }
      }
      continue;
    }
    cut_plane[ncut] = static_cast<std::uint8_t>(g);
    cut_depth[ncut] = static_cast<std::uint8_t>(npos);
    if (best < 0 || npos > cut_depth[best]) {
      best = ncut;
      best_row = r;
    }
    ++ncut;
  }

  // 5. Clip, deepest plane first (its distances are already in the table).
  {
    int w = 0;
    for (int f = 0; f < nfa; ++f) {
      m0.fbeg[f] = static_cast<std::uint16_t>(w);
      m0.plane[f] = static_cast<std::uint8_t>(f);
      for (int k = 0; k < a.face_size(f); ++k) m0.idx[w++] = static_cast<std::uint8_t>(a.face_vertex(f, k));
    }
    m0.nf = nfa;
    m0.fbeg[nfa] = static_cast<std::uint16_t>(w);
  }
  ClipMesh* cur = &m0;
  if (ncut > 0) {
    std::swap(cut_plane[0], cut_plane[best]);
    std::swap(cut_depth[0], cut_depth[best]);
    for (int k = 2; k < ncut; ++k) {  // remaining planes by decreasing number of A vertices cut off
      const std::uint8_t pl = cut_plane[k], dp = cut_depth[k];
      int j = k - 1;
      while (j >= 1 && cut_depth[j] < dp) {
        cut_plane[j + 1] = cut_plane[j];
        cut_depth[j + 1] = cut_depth[j];
        --j;
      }
      cut_plane[j + 1] = pl;
      cut_depth[j + 1] = dp;
    }
    ClipMesh* next = &m1;
    std::array<double, ClipMesh::kMaxV> s;
    for (int k = 0; k < ncut; ++k) {
      const int g = cut_plane[k];
      const Vec3& n = nrm[nfa + g];
      const double* sk = row[best_row].data();
      if (k > 0) {
        for (int i = 0; i < cur->nv; ++i) s[i] = n.dot(cur->v[i]) - db[g];
        sk = s.data();
      }
      const ClipResult r = clip_mesh(*cur, sk, eps, n, nfa + g, *next);
      if (r == ClipResult::kNoCut) continue;
      if (r != ClipResult::kCut) {
        // Empty (or, unreachable for valid input, over capacity): V = 0. Remember a separating face if any.
        if (hint) hint->separating_face = static_cast<std::int16_t>(find_separating_face(a, b));
        return false;
      }
      std::swap(cur, next);
    }
  }
  if (hint) hint->separating_face = -1;

  // 6. Integrate over the faces of I, pyramids from the vertex mean r0.
  Vec3 r0 = Vec3::Zero();
  for (int i = 0; i < cur->nv; ++i) r0 += cur->v[i];
  r0 /= cur->nv;
  std::array<Vec3, ClipMesh::kMaxV>& rel = cur == &m0 ? m1.v : m0.v;  // the idle buffer's vertex storage
  for (int i = 0; i < cur->nv; ++i) rel[i] = cur->v[i] - r0;
  double vol6 = 0.0;                                      // 6 V
  Vec3 mom24 = Vec3::Zero();                              // 24 ∫ (x − r0) dV
  Vec3 S2[3] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  // 2 Σ A_f n_f per kind (A, B, both)
  Vec3 M6[3] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  // 6 Σ A_f (c_f − r0) × n_f per kind
  for (int f = 0; f < cur->nf; ++f) {
    const int bgn = cur->fbeg[f], m = cur->fbeg[f + 1] - bgn;
    const Vec3& n = nrm[cur->plane[f]];
    const Vec3& p0 = rel[cur->idx[bgn]];
    double a2 = 0.0;           // 2 A_f
    Vec3 q6 = Vec3::Zero();    // 6 A_f (c_f − r0)
    Vec3 e1 = rel[cur->idx[bgn + 1]] - p0;
    for (int k = 2; k < m; ++k) {
      const Vec3 e2 = rel[cur->idx[bgn + k]] - p0;
      const double t = n.dot(e1.cross(e2));
      a2 += t;
      q6 += t * (e1 + e2);
      e1 = e2;
    }
    q6 += (3.0 * a2) * p0;
    const double h = n.dot(p0);
    vol6 += a2 * h;
    mom24 += h * q6;
    const int kind = cur->both[f] ? 2 : (cur->plane[f] < nfa ? 0 : 1);
    S2[kind] += a2 * n;
    M6[kind] += q6.cross(n);
  }
  const double V = vol6 / 6.0;
  if (!(V > 0.0) || !std::isfinite(V)) return false;
  const Vec3 c = mom24 / (4.0 * vol6);  // relative to r0
  const Vec3 Sa = 0.5 * S2[0] + 0.25 * S2[2];
  const Vec3 Sb = 0.5 * S2[1] + 0.25 * S2[2];
  out.volume = V;
  out.centroid = o + r0 + c;
  out.area_vector = Sa;
  out.moment_a = (M6[0] + 0.5 * M6[2]) / 6.0 - c.cross(Sa);
  out.moment_b = (M6[1] + 0.5 * M6[2]) / 6.0 - c.cross(Sb);
  return true;
}

}  // namespace ridgedem::geometry
