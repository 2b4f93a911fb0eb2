// ridgedem/geometry/overlap.cpp — intersection of two posed convex polyhedra (MODEL.md §4.2–4.4).
//
// Algorithm: A is clipped successively by the half-spaces of B's faces. The working polytope is A's surface as
// a graph of simple (degree-3) vertices (VertexGraph, precomputed with the polyhedron; vertices of higher degree
// are chains of coincident simple ones), each corner labelled with its face's plane: one of A's faces or one of
// B's planes. A clip is done in place (after Powell & Abel 2015, J. Comput. Phys. 297, §3.1): the vertices
// beyond the plane (distance > eps, a tolerance relative to the pair's size and distance from the origin) are
// cut off, every kept–cut edge gets a new vertex, and the new vertices are linked into the cap by walking each
// face they open through the cut-off part to its next new vertex. Only the cut corner is touched, topology
// never depends on a tolerance, and a polytope stays simple whatever the round-off.
// Integration: each face of I is a planar polygon on a known plane (n_f), walked from the graph, so with the
// fan apex r0 (the vertex mean of I) the pyramid over face f has volume A_f h_f / 3 and first moment
// (3/4) V_f c_f about r0 (h_f = n_f·(x_f − r0)); S and the moments (MODEL.md §4.2, §4.3) come from the
// faces' vector areas A_f n_f and first moments A_f c_f. A face of A lying in a plane of B with the same
// outward normal (floe neighbours' tops and bottoms) is flagged "both" and split half to each body.
//
// Early outs: the temporal-coherence hint (last separating face), the AABB test, and the separating-plane
// test on B's face normals, which comes with the distance table. A pair separated only by an A face or an
// edge–edge direction is found empty by the clipping; the A face that separates (if any) is then stored in the
// hint so the next call rejects at once.
// Plane order and temporal coherence: without a hint, the distance table of A's vertices against every plane of
// B gives the planes that cut A, applied deepest first (so later planes see a small polytope). The plane clipped
// first is kept in the hint; while it still cuts A, the next call computes only its row of the table and tests
// the other planes on the clipped polytope (rejecting those that keep its bounding sphere at once) — contacts
// barely move between steps, so this skips most of the table.
//
// Accuracy: everything is computed relative to a local origin on a coarse binary grid near the pair, so the
// shift is exact; B's planes are re-anchored at one of their own vertices in that frame.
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

// Test hook: 1 makes the integration always scan the corners (verification/geometry/test_overlap_scan.cpp
// compiles this file so and compares with the library bit for bit).
#ifndef RIDGEDEM_OVERLAP_FORCE_SCAN
#define RIDGEDEM_OVERLAP_FORCE_SCAN 0
#endif

// Turning at a vertex of the graph (VertexGraph conventions): arrived through slot t, a face walk leaves
// counter-clockwise through kLeave[t] = (t + 2) % 3; walking the face the other way, through kBack[t] = (t + 1) % 3.
constexpr std::uint8_t kLeave[3] = {2, 0, 1};
constexpr std::uint8_t kBack[3] = {1, 2, 0};

constexpr double kOnPlaneUlps = 32.0;  // on-plane tolerance / (round-off × (size + |coordinates|))
constexpr int kMaxPlanes = 2 * ConvexPolyhedron::kMaxFaces;

// Scalar on purpose: the loops run a handful of iterations, where GCC's vectorised versions only add overhead.
#if defined(__GNUC__) && !defined(__clang__)
#define RIDGEDEM_SCALAR_LOOPS __attribute__((optimize("no-tree-vectorize")))
#else
#define RIDGEDEM_SCALAR_LOOPS
#endif

// The working polytope: a graph of simple vertices (VertexGraph conventions, with the reverse slots rev kept
// up to date), clipped in place. The intersection of two polyhedra has at most 2 kMaxFaces faces, hence
// 4 kMaxFaces − 4 simple vertices; a clip appends its new vertices before the cut-off ones are removed, so the
// buffer holds twice that.
struct Polytope {
  static constexpr int kCap = 8 * ConvexPolyhedron::kMaxFaces;
  int nv = 0;
  std::array<Vec3, kCap> x;
  std::array<std::array<std::uint8_t, 3>, kCap> nbr;
  std::array<std::array<std::uint8_t, 3>, kCap> rev;
  std::array<std::array<std::uint8_t, 3>, kCap> face;  ///< A faces 0..nA−1, B planes nA..
};
static_assert(Polytope::kCap <= 256 && kMaxPlanes <= 256, "indices are stored as uint8");

enum class ClipResult { kNoCut, kCut, kEmpty, kOverflow };

// New vertex n of P on the edge from kept vertex i (slot j there; P.face[i] given as fi) to a cut-off vertex,
// at x: its neighbour 0 is i, its faces are the two faces of the edge and the cap plane pl; i now points at n.
// Neighbours 1 and 2 (the cap) are set by link_cap.
inline void start_new_vertex(Polytope& P, int n, const Vec3& x, int i, int j,
                             const std::array<std::uint8_t, 3>& fi, int pl) {
  P.x[n] = x;
  P.nbr[n][0] = static_cast<std::uint8_t>(i);
  P.rev[n][0] = static_cast<std::uint8_t>(j);
  P.face[n][0] = fi[(j + 2) % 3];
  P.face[n][1] = static_cast<std::uint8_t>(pl);
  P.face[n][2] = fi[j];
  P.nbr[i][j] = static_cast<std::uint8_t>(n);
  P.rev[i][j] = 0;
}

// The point of a kept–cut edge on the plane: s_i <= eps < s_k; a kept end on the plane (s_i >= 0) is the point.
inline Vec3 edge_point(const Vec3& xi, double si, const Vec3& xk, double sk) {
  const double t = si < 0.0 ? si / (si - sk) : 0.0;
  return xi + t * (xk - xi);
}

// Cap edge n → b: b follows n on the face n opens (face[n][2]).
inline void link_cap(Polytope& P, int n, int b) {
  P.nbr[n][2] = static_cast<std::uint8_t>(b);
  P.rev[n][2] = 1;
  P.nbr[b][1] = static_cast<std::uint8_t>(n);
  P.rev[b][1] = 2;
}

// Clips P in place by the half-space of plane `pl` given the vertex distances s (signed, outward). A vertex
// with s > eps is cut off; one with s <= eps is kept (within eps of the plane it lies on it: an edge from it
// to a cut-off vertex ends at it). Every kept–cut edge gets a new vertex; the new vertices are joined into the
// cap by walking each face they open through the cut-off part to the next new vertex on the same face (the
// in-place clip of Powell & Abel 2015, J. Comput. Phys. 297, §3.1: no cap sorting and no tolerance-dependent
// chaining, the topology stays that of a simple polytope whatever the round-off). The kept–cut edges are
// found from whichever side has fewer vertices.
// Numbering: the cut-off vertices' slots (holes, ascending) are refilled from the end of the list old vertices
// + new vertices in creation order, so the last new vertex fills the first hole; holes left when the new
// vertices run out take the last live old vertices. Since the number of new vertices is known before any is
// written, each new vertex is written once, straight into its final slot with its final neighbours (no copy
// and no re-pointing of its neighbours); only old vertices that fill holes are moved and re-pointed.
// The distances are computed here, in the pass that classifies the vertices: s_i = n·x_i − d (the plane (n, d)
// in the local frame); `non` returns the number of vertices on the plane (|s| <= eps).
RIDGEDEM_SCALAR_LOOPS ClipResult clip(Polytope& P, const Vec3& n, double d, double eps, int pl, int& non) {
  const int nv0 = P.nv;
  const double nx = n.x(), ny = n.y(), nz = n.z();
  std::array<double, Polytope::kCap> s;
  std::array<std::uint8_t, Polytope::kCap> cut, list, keep;  // the cut-off and (when needed) the kept vertices
  int npos = 0, nneg = 0, i0 = 0;
#if defined(__SSE2__)
  {  // two vertices per instruction, in the operation order of the scalar loop below (the same bits)
    const __m128d vx = _mm_set1_pd(nx), vy = _mm_set1_pd(ny), vz = _mm_set1_pd(nz), vd = _mm_set1_pd(d);
    const __m128d vpe = _mm_set1_pd(eps), vne = _mm_set1_pd(-eps);
    static_assert(sizeof(Vec3) == 3 * sizeof(double), "P.x is a flat array of coordinates");
    const double* xp = P.x[0].data();
    for (; i0 + 2 <= nv0; i0 += 2) {
      const double* p = xp + 3 * i0;
      const __m128d a = _mm_loadu_pd(p), b = _mm_loadu_pd(p + 2), c = _mm_loadu_pd(p + 4);
      const __m128d xs = _mm_shuffle_pd(a, b, 0b10), ys = _mm_shuffle_pd(a, c, 0b01), zs = _mm_shuffle_pd(b, c, 0b10);
      const __m128d si = _mm_sub_pd(
          _mm_add_pd(_mm_add_pd(_mm_mul_pd(vx, xs), _mm_mul_pd(vy, ys)), _mm_mul_pd(vz, zs)), vd);
      _mm_storeu_pd(s.data() + i0, si);
      const int cm = _mm_movemask_pd(_mm_cmpgt_pd(si, vpe)), nm = _mm_movemask_pd(_mm_cmplt_pd(si, vne));
      const int c0 = cm & 1, c1 = cm >> 1;
      cut[i0] = static_cast<std::uint8_t>(c0);
      cut[i0 + 1] = static_cast<std::uint8_t>(c1);
      list[npos] = static_cast<std::uint8_t>(i0);
      npos += c0;
      list[npos] = static_cast<std::uint8_t>(i0 + 1);
      npos += c1;
      nneg += (nm & 1) + (nm >> 1);
    }
  }
#endif
  for (int i = i0; i < nv0; ++i) {  // branch-free: the classes are unpredictable
    const double si = s[i] = nx * P.x[i].x() + ny * P.x[i].y() + nz * P.x[i].z() - d;
    const int c = si > eps;
    cut[i] = static_cast<std::uint8_t>(c);
    list[npos] = static_cast<std::uint8_t>(i);
    npos += c;
    nneg += si < -eps;
  }
  const int nkeep = nv0 - npos;
  non = nkeep - nneg;
  if (npos == 0) return ClipResult::kNoCut;
  if (nneg == 0) return ClipResult::kEmpty;  // nothing strictly inside: at most a touching face, V = 0
  // The new vertices m = 0, 1, .. in creation order: kept end (ei, slot ej there) and position xn. The cut-off
  // end's slot towards the edge is overwritten with nv0 + m, which marks the edge for the cap walk (the cut-off
  // vertices' rows are discarded afterwards).
  const int room = Polytope::kCap - nv0;
  std::array<std::uint8_t, 3 * Polytope::kCap> ei, ej, ek, ejk;  // 3 per vertex of the side searched
  std::array<Vec3, Polytope::kCap> xn;
  // Found branch-free (whether an edge is kept–cut is unpredictable): every candidate edge is written, and the
  // count advances only for a kept–cut one.
  int nn = 0;
  if (npos <= nkeep) {
    for (int q = 0; q < npos; ++q) {
      const int k = list[q];
      for (int jk = 0; jk < 3; ++jk) {
        const int i = P.nbr[k][jk];  // < nv0: every neighbour is live at entry
        ei[nn] = static_cast<std::uint8_t>(i);
        ej[nn] = P.rev[k][jk];
        ek[nn] = static_cast<std::uint8_t>(k);
        ejk[nn] = static_cast<std::uint8_t>(jk);
        nn += 1 - cut[i];
      }
    }
  } else {
    for (int i = 0, q = 0; i < nv0; ++i) {
      keep[q] = static_cast<std::uint8_t>(i);
      q += 1 - cut[i];
    }
    for (int q = 0; q < nkeep; ++q) {
      const int i = keep[q];
      for (int j = 0; j < 3; ++j) {
        const int k = P.nbr[i][j];
        ei[nn] = static_cast<std::uint8_t>(i);
        ej[nn] = static_cast<std::uint8_t>(j);
        ek[nn] = static_cast<std::uint8_t>(k);
        ejk[nn] = P.rev[i][j];
        nn += cut[k];
      }
    }
  }
  if (nn > room) return ClipResult::kOverflow;
  for (int m = 0; m < nn; ++m) {
    const int i = ei[m], k = ek[m];
    xn[m] = edge_point(P.x[i], s[i], P.x[k], s[k]);
    P.nbr[k][ejk[m]] = static_cast<std::uint8_t>(nv0 + m);
  }
  // Cap edges: from new vertex m along the face it opens (entered at the cut-off end) to the next new vertex.
  // The walk's first two steps are taken without a branch (the next new vertex is one or two steps on for most
  // edges, which one is unpredictable); longer walks go on in the loop.
  std::array<std::uint8_t, Polytope::kCap> next, prev;  // on the cap, as creation indices
  for (int m = 0; m < nn; ++m) {
    int cur = ek[m], sl = ejk[m];  // sl: the slot we arrived through at cur
    int c = kLeave[sl];
    int nxt = P.nbr[cur][c];
    const bool done = nxt >= nv0;
    const int sl1 = P.rev[cur][c];
    cur = done ? cur : nxt;  // when done, the second step repeats the first
    sl = done ? sl : sl1;
    c = kLeave[sl];
    nxt = P.nbr[cur][c];
    int steps = 1;
    while (nxt < nv0) {
      sl = P.rev[cur][c];
      cur = nxt;
      if (++steps > nv0) return ClipResult::kOverflow;  // unreachable: a face loop that opens also closes
      c = kLeave[sl];
      nxt = P.nbr[cur][c];
    }
    next[m] = static_cast<std::uint8_t>(nxt - nv0);
    prev[nxt - nv0] = static_cast<std::uint8_t>(m);
  }
  // Final slots: the last nf new vertices fill the first nf holes (the last one the first hole), the others
  // follow the old vertices.
  const int nf = std::min(npos, nn);
  std::array<std::uint8_t, Polytope::kCap> slot;
  for (int m = 0; m < nn - nf; ++m) slot[m] = static_cast<std::uint8_t>(nv0 + m);
  for (int m = nn - nf; m < nn; ++m) slot[m] = list[nn - 1 - m];
  for (int m = 0; m < nn; ++m) {
    const int v = slot[m], i = ei[m], j = ej[m];
    P.x[v] = xn[m];
    P.nbr[v] = {static_cast<std::uint8_t>(i), slot[prev[m]], slot[next[m]]};
    P.rev[v] = {static_cast<std::uint8_t>(j), 2, 1};
    P.face[v] = {P.face[i][(j + 2) % 3], static_cast<std::uint8_t>(pl), P.face[i][j]};
    P.nbr[i][j] = static_cast<std::uint8_t>(v);
    P.rev[i][j] = 0;
  }
  // Holes left (more vertices cut off than made): each takes the last live old vertex, whose neighbours are
  // re-pointed.
  int w = nv0 + nn - nf;
  for (int q = nf; q < npos; ++q) {
    const int h = list[q];  // ascending
    while (w > h && cut[w - 1]) --w;
    if (h >= w) break;
    const int L = --w;
    P.x[h] = P.x[L];
    P.nbr[h] = P.nbr[L];
    P.rev[h] = P.rev[L];
    P.face[h] = P.face[L];
    for (int j = 0; j < 3; ++j) P.nbr[P.nbr[h][j]][P.rev[h][j]] = static_cast<std::uint8_t>(h);
  }
  P.nv = w;
  return w >= 4 ? ClipResult::kCut : ClipResult::kEmpty;
}

// The first clip, straight from A's graph (vertex positions va, distances sv per polyhedron vertex): writes
// only the kept vertices and the new ones into P, which is what clip() on a copy of the whole graph would
// leave, without copying the cut-off part (usually most of A) or refilling its slots.
RIDGEDEM_SCALAR_LOOPS ClipResult first_clip(const VertexGraph& gr, const Vec3* wa, const Vec3& o, const double* sv,
                                            double eps, int pl, Polytope& P) {
  const int ng = gr.n;
  std::array<std::uint8_t, VertexGraph::kMax> cut, remap, keep;
  int nk = 0, nneg = 0;
  for (int i = 0; i < ng; ++i) {
    const double si = sv[gr.vertex[i]];
    const int c = si > eps;
    cut[i] = static_cast<std::uint8_t>(c);
    keep[nk] = static_cast<std::uint8_t>(i);
    remap[i] = static_cast<std::uint8_t>(nk);
    nk += 1 - c;
    nneg += si < -eps;
  }
  if (nneg == 0) return ClipResult::kEmpty;
  // The kept vertices, renumbered in order; their kept–cut edges are listed branch-free (every slot is written,
  // the count advances for a cut-off neighbour) and get their new vertices afterwards, in the same order.
  std::array<std::uint8_t, 3 * VertexGraph::kMax> pend;  // kept–cut edges as 4 ik + j
  int np = 0;
  for (int ik = 0; ik < nk; ++ik) {
    const int i = keep[ik];
    P.x[ik] = wa[gr.vertex[i]] - o;
    P.face[ik] = gr.face[i];
    for (int j = 0; j < 3; ++j) {
      const int k = gr.nbr[i][j];
      P.nbr[ik][j] = remap[k];
      P.rev[ik][j] = gr.rev[i][j];
      pend[np] = static_cast<std::uint8_t>(4 * ik + j);
      np += cut[k];
    }
  }
  if (nk + np > Polytope::kCap) return ClipResult::kOverflow;
  std::array<std::uint8_t, Polytope::kCap> far, far_slot;  // per new vertex: cut-off end (graph) and its slot
  const int nv = nk + np;
  for (int n = nk; n < nv; ++n) {
    const int ik = pend[n - nk] >> 2, j = pend[n - nk] & 3, i = keep[ik];
    const int k = gr.nbr[i][j];
    const int vi = gr.vertex[i], vk = gr.vertex[k];
    start_new_vertex(P, n, edge_point(wa[vi] - o, sv[vi], wa[vk] - o, sv[vk]), ik, j, gr.face[i], pl);
    far[n] = static_cast<std::uint8_t>(k);
    far_slot[n] = gr.rev[i][j];
  }
  if (nv == nk) {  // nothing cut: the whole graph (the caller only calls this for a plane that cuts A)
    P.nv = nk;
    return ClipResult::kNoCut;
  }
  // Cap edges: from each new vertex n (on kept i → cut-off k, face F = face[n][2]) to the new vertex b that
  // follows it on F, walking whichever part of F is shorter in total: forwards through the cut-off part in the
  // graph (an edge back to a kept vertex i' through slot r there ends at the new vertex P.nbr[remap[i']][r]),
  // or backwards through the kept part in P (arriving at v from nbr[t], the previous vertex is nbr[(t+1) % 3]).
  if (nk < ng - nk) {
    for (int n = nk; n < nv; ++n) {  // the first two steps branch-free, as in clip()
      int cur = P.nbr[n][0], t = P.rev[n][0];
      int c = kBack[t];
      int nxt = P.nbr[cur][c];
      const bool done = nxt >= nk;
      const int t1 = P.rev[cur][c];
      cur = done ? cur : nxt;  // when done, the second step repeats the first
      t = done ? t : t1;
      c = kBack[t];
      nxt = P.nbr[cur][c];
      int steps = 1;
      while (nxt < nk) {
        t = P.rev[cur][c];
        cur = nxt;
        if (++steps > ng) return ClipResult::kOverflow;  // unreachable: a face loop that opens also closes
        c = kBack[t];
        nxt = P.nbr[cur][c];
      }
      link_cap(P, n, nxt);
    }
  } else {
    for (int n = nk; n < nv; ++n) {
      int cur = far[n], sl = far_slot[n];
      int c = kLeave[sl];
      int nxt = gr.nbr[cur][c];
      const bool done = !cut[nxt];
      const int sl1 = gr.rev[cur][c];
      cur = done ? cur : nxt;
      sl = done ? sl : sl1;
      c = kLeave[sl];
      nxt = gr.nbr[cur][c];
      int steps = 1;
      while (cut[nxt]) {
        sl = gr.rev[cur][c];
        cur = nxt;
        if (++steps > ng) return ClipResult::kOverflow;  // unreachable: a face loop that opens also closes
        c = kLeave[sl];
        nxt = gr.nbr[cur][c];
      }
      link_cap(P, n, P.nbr[remap[nxt]][gr.rev[cur][c]]);
    }
  }
  P.nv = nv;
  return nv >= 4 ? ClipResult::kCut : ClipResult::kEmpty;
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

// Signed distances s[i] = n·v_i − d of the vertex columns (x, y, z)[0..nv) and the numbers strictly outside
// (npos) and strictly inside (nneg). Two vertices per SSE2 instruction, in the same operation order as the
// scalar tail and as the per-vertex loops of overlap(), so every path gives the same bits.
void distance_row(const double* x, const double* y, const double* z, int nv, const Vec3& n, double d, double eps,
                  double* s, int& npos, int& nneg) {
  const double nx = n.x(), ny = n.y(), nz = n.z();
  npos = nneg = 0;
  int i0 = 0;
#if defined(__SSE2__)
  {
    const __m128d vx = _mm_set1_pd(nx), vy = _mm_set1_pd(ny), vz = _mm_set1_pd(nz), vd = _mm_set1_pd(d);
    const __m128d vpe = _mm_set1_pd(eps), vne = _mm_set1_pd(-eps);
    __m128i cp = _mm_setzero_si128(), cn = _mm_setzero_si128();
    for (; i0 + 2 <= nv; i0 += 2) {
      const __m128d si = _mm_sub_pd(
          _mm_add_pd(_mm_add_pd(_mm_mul_pd(vx, _mm_load_pd(&x[i0])), _mm_mul_pd(vy, _mm_load_pd(&y[i0]))),
                     _mm_mul_pd(vz, _mm_load_pd(&z[i0]))),
          vd);
      _mm_storeu_pd(s + i0, si);
      cp = _mm_sub_epi64(cp, _mm_castpd_si128(_mm_cmpgt_pd(si, vpe)));
      cn = _mm_sub_epi64(cn, _mm_castpd_si128(_mm_cmplt_pd(si, vne)));
    }
    npos = static_cast<int>(_mm_cvtsi128_si64(cp) + _mm_cvtsi128_si64(_mm_unpackhi_epi64(cp, cp)));
    nneg = static_cast<int>(_mm_cvtsi128_si64(cn) + _mm_cvtsi128_si64(_mm_unpackhi_epi64(cn, cn)));
  }
#endif
  for (int i = i0; i < nv; ++i) {
    s[i] = nx * x[i] + ny * y[i] + nz * z[i] - d;
    npos += s[i] > eps;
    nneg += s[i] < -eps;
  }
}

// A plane of B that does not cut A: an A face lying in it with the same outward normal lies on both
// boundaries (s: the distances of A's vertices to the plane).
void mark_coplanar(const ConvexPolyhedron& a, const Vec3& n, const double* s, double eps, std::uint8_t* both) {
  for (int f = 0; f < a.num_faces(); ++f) {
    if (both[f] || a.normal(f).dot(n) <= 0.0) continue;
    bool all_on = true;
    for (int k = 0; k < a.face_size(f) && all_on; ++k) all_on = std::abs(s[a.face_vertex(f, k)]) <= eps;
    if (all_on) both[f] = 1;
  }
}

// ---- overlap(), in named steps: set-up (hint, boxes, local frame), the cut plan (coherent or from the whole
// distance table), the clipping, and the integration over the faces of the intersection.

// The pair in the local frame: set up once, read by the planning, the clipping and the integration.
struct PairFrame {
  int nva = 0, nfa = 0, nfb = 0;
  double eps = 0.0;   // on-plane tolerance
  Vec3 o;             // local origin (exactly representable shift)
  alignas(16) std::array<double, ConvexPolyhedron::kMaxVertices> ax, ay, az;  // A's vertices as columns
  std::array<std::uint8_t, ConvexPolyhedron::kMaxFaces> both;  // A face lying in a B plane, same outward normal
  const Vec3* na = nullptr;                                    // A's face normals (world)
  const Vec3* nb = nullptr;                                    // B's face normals (world)
  std::array<double, ConvexPolyhedron::kMaxFaces> db;          // B's plane offsets in the frame (when anchored)
  std::array<std::array<double, ConvexPolyhedron::kMaxVertices>, 2> row;  // first cutting row + scratch

  // B's plane g re-anchored at one of its vertices in the local frame.
  double anchor(const ConvexPolyhedron& b, int g) const { return nb[g].dot(b.vertex(b.face_vertex(g, 0)) - o); }
  // The normal of plane pl of the pair: A's faces 0 .. nfa−1, then B's.
  const Vec3& nrm(int pl) const { return pl < nfa ? na[pl] : nb[pl - nfa]; }
};

// The planes of B that cut A, in clipping order (the first from its table row `first_row`).
struct CutPlan {
  std::array<std::uint8_t, ConvexPolyhedron::kMaxFaces> plane, depth;
  int n = 0, first_row = 0;
  bool coherent = false;  // planned from the hint's first cut: the others are tested on the clipped polytope
};

// 1. Temporal coherence: the plane that separated last time.
inline bool hint_separates(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const OverlapHint* hint) {
  if (!hint || hint->separating_face < 0) return false;
  const int f = hint->separating_face, nfa = a.num_faces();
  if (f < nfa) return separates(a.normal(f), a.offset(f), b);
  if (f - nfa < b.num_faces()) return separates(b.normal(f - nfa), b.offset(f - nfa), a);
  return false;
}

// 2.–3. AABBs (false: disjoint), then the tolerance, the local origin, A and every face normal in that frame.
inline bool set_up_frame(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Aabb& box_a, const Aabb& box_b,
                         OverlapHint* hint, PairFrame& F) {
  const Vec3 &loa = box_a.lo, &hia = box_a.hi, &lob = box_b.lo, &hib = box_b.hi;
  if ((hia.array() < lob.array()).any() || (hib.array() < loa.array()).any()) {
    if (hint) hint->separating_face = -1;
    return false;
  }
  const double mag = std::max(std::max(loa.cwiseAbs().maxCoeff(), hia.cwiseAbs().maxCoeff()),
                              std::max(lob.cwiseAbs().maxCoeff(), hib.cwiseAbs().maxCoeff()));
  const double size = std::max((hia - loa).maxCoeff(), (hib - lob).maxCoeff());
  F.eps = kOnPlaneUlps * std::numeric_limits<double>::epsilon() * (size + mag);
  F.o = detail::exact_shift_origin(0.25 * ((loa + hia) + (lob + hib)), mag);
  for (int i = 0; i < F.nva; ++i) {
    const Vec3 v = a.vertex(i) - F.o;  // A's vertices in the frame, as columns (first_clip recomputes them)
    F.ax[i] = v.x();
    F.ay[i] = v.y();
    F.az[i] = v.z();
  }
  for (int f = 0; f < F.nfa; ++f) F.both[f] = 0;
  // B's planes are re-anchored in the frame only when needed (anchor()): a plane that the polytope's bounding
  // sphere clears in world coordinates never is (clip_pair).
  F.na = &a.normal(0);
  F.nb = &b.normal(0);
  return true;
}

// 4a. Temporal coherence: the plane clipped first last time usually still cuts deepest. Then only its row of
// the table is computed; the other planes are tested on the clipped polytope (clip_pair), which is small.
// False: that plane separates the pair (hint updated).
inline bool plan_from_hint(const ConvexPolyhedron& b, PairFrame& F, OverlapHint* hint, CutPlan& plan) {
  if (!(hint && hint->first_cut >= 0 && hint->first_cut < F.nfb)) return true;
  const int g = hint->first_cut;
  F.db[g] = F.anchor(b, g);
  int npos, nneg;
  distance_row(F.ax.data(), F.ay.data(), F.az.data(), F.nva, F.nb[g], F.db[g], F.eps, F.row[0].data(), npos,
               nneg);
  if (nneg == 0) {  // A lies on or outside this plane of B
    hint->separating_face = static_cast<std::int16_t>(F.nfa + g);
    hint->first_cut = -1;
    return false;
  }
  if (npos > 0) {
    plan.coherent = true;
    plan.plane[0] = static_cast<std::uint8_t>(g);
    plan.n = 1;
    for (int h = 0; h < F.nfb; ++h)
      if (h != g) plan.plane[plan.n++] = static_cast<std::uint8_t>(h);
  }
  return true;
}

// 4b. Otherwise the whole table: separation, coplanarity, and the planes that cut, deepest first. False: a
// plane of B separates the pair (hint updated).
inline bool plan_from_table(const ConvexPolyhedron& a, const ConvexPolyhedron& b, PairFrame& F, OverlapHint* hint,
                            CutPlan& plan) {
  const double eps = F.eps;  // locals: distance_row and mark_coplanar are out of line
  const int nfa = F.nfa, nva = F.nva, nfb = F.nfb;
  const Vec3 o = F.o;
  int best = -1;
  for (int g = 0; g < nfb; ++g) {
    const int r = best >= 0 ? 1 - plan.first_row : plan.first_row;
    const Vec3& n = F.nb[g];
    F.db[g] = n.dot(b.vertex(b.face_vertex(g, 0)) - o);
    int npos, nneg;
    distance_row(F.ax.data(), F.ay.data(), F.az.data(), nva, n, F.db[g], eps, F.row[r].data(), npos, nneg);
    if (nneg == 0) {  // A lies on or outside this plane of B
      if (hint) hint->separating_face = static_cast<std::int16_t>(nfa + g);
      return false;
    }
    if (npos == 0) {  // does not cut A
      if (nva - nneg >= 3) mark_coplanar(a, n, F.row[r].data(), eps, F.both.data());
      continue;
    }
    plan.plane[plan.n] = static_cast<std::uint8_t>(g);
    plan.depth[plan.n] = static_cast<std::uint8_t>(npos);
    if (best < 0 || npos > plan.depth[best]) {
      best = plan.n;
      plan.first_row = r;
    }
    ++plan.n;
  }
  if (plan.n > 0) {
    std::swap(plan.plane[0], plan.plane[best]);
    std::swap(plan.depth[0], plan.depth[best]);
    for (int k = 2; k < plan.n; ++k) {  // remaining planes by decreasing number of A vertices cut off
      const std::uint8_t pl = plan.plane[k], dp = plan.depth[k];
      int j = k - 1;
      while (j >= 1 && plan.depth[j] < dp) {
        plan.plane[j + 1] = plan.plane[j];
        plan.depth[j + 1] = plan.depth[j];
        --j;
      }
      plan.plane[j + 1] = pl;
      plan.depth[j + 1] = dp;
    }
  }
  return true;
}

// 5. Clip A by the planned planes into P: the first from its table row (per polyhedron vertex), the others
// from distances on the current polytope. False: the intersection is empty (hint updated).
inline bool clip_pair(const ConvexPolyhedron& a, const ConvexPolyhedron& b, PairFrame& F, const CutPlan& plan,
                      OverlapHint* hint, Polytope& P) {
  const VertexGraph& gr = a.graph();
  if (plan.n == 0) {  // A lies inside every plane of B
    P.nv = gr.n;
    for (int i = 0; i < gr.n; ++i) {
      P.x[i] = a.vertex(gr.vertex[i]) - F.o;
      P.nbr[i] = gr.nbr[i];
      P.rev[i] = gr.rev[i];
      P.face[i] = gr.face[i];
    }
  }
  // The frame's scalars as locals: the clip kernels are out of line and could otherwise force reloads.
  const double eps = F.eps;
  const int nfa = F.nfa, nva = F.nva;
  const Vec3 o = F.o;
  auto empty = [&] {  // V = 0 (or, unreachable for valid input, over capacity): remember a separating face if any
    if (hint) {
      hint->separating_face = static_cast<std::int16_t>(find_separating_face(a, b));
      hint->first_cut = -1;
    }
    return false;
  };
  if (plan.n == 0) return true;
  // The first plane cuts A (4a, 4b).
  const ClipResult r0 = first_clip(gr, &a.vertex(0), o, F.row[plan.first_row].data(), eps, nfa + plan.plane[0], P);
  if (r0 != ClipResult::kCut && r0 != ClipResult::kNoCut) return empty();
  // The other planes, less those that keep the bounding sphere of the first cut's polytope (about its vertex
  // mean) with margin: they keep every vertex strictly inside, then and after any further cut. Tested in world
  // coordinates (world offset, centre sc + o): the margin 2 eps dwarfs the round-off of either distance
  // (~ε (size + |coordinates|)). The test is done for all of them first, and the survivors listed branch-free
  // (which planes survive is unpredictable).
  Vec3 scw = Vec3::Zero();
  double sr = std::numeric_limits<double>::infinity();
  if (r0 == ClipResult::kCut) {
    Vec3 sc = Vec3::Zero();
    for (int i = 0; i < P.nv; ++i) sc += P.x[i];
    sc /= P.nv;
    double r2 = 0.0;
    for (int i = 0; i < P.nv; ++i) r2 = std::max(r2, (P.x[i] - sc).squaredNorm());
    sr = std::sqrt(r2);
    scw = sc + o;
  }
  std::array<std::uint8_t, ConvexPolyhedron::kMaxFaces> cand;
  int nc = 0;
  // The frame offsets (B's planes re-anchored at one of their vertices) are computed here for every plane: their
  // loads (B's face loops and vertices, often not in cache) then overlap instead of stalling each clip.
  for (int k = 1; k < plan.n; ++k) {
    const int g = plan.plane[k];
    const Vec3& n = F.nb[g];
    F.db[g] = n.dot(b.vertex(b.face_vertex(g, 0)) - o);
    cand[nc] = static_cast<std::uint8_t>(g);
    nc += !(n.x() * scw.x() + n.y() * scw.y() + n.z() * scw.z() - b.offset(g) + sr < -2.0 * eps);
  }
  for (int k = 0; k < nc; ++k) {
    const int g = cand[k];
    const Vec3& n = F.nb[g];
    const double d = F.db[g];
    int non;  // vertices on the plane
    const ClipResult r = clip(P, n, d, eps, nfa + g, non);
    if (r == ClipResult::kCut) continue;
    if (r != ClipResult::kNoCut) return empty();
    if (plan.coherent && non >= 3) {  // no cut; coplanarity as in 4b, from this plane's distances of A's vertices
      int pa, na;
      distance_row(F.ax.data(), F.ay.data(), F.az.data(), nva, n, F.db[g], eps, F.row[1].data(), pa, na);
      if (pa == 0) mark_coplanar(a, n, F.row[1].data(), eps, F.both.data());
    }
  }
  return true;
}

// 6. Integrate over the faces of I (walked from the graph), pyramids from the vertex mean r0. False: no volume.
// Each face is walked once, counter-clockwise from its first corner in the order (vertex, slot), and the faces
// are summed in the order of those corners; the face sums are exactly those of a scan over the corners that
// walks every face not yet seen. The faces' first corners are found without that scan (whose branches are
// unpredictable): a face is the loop of the corners labelled with its plane, so the first corner of each label
// starts a walk. That holds for every polytope the clipper makes, and it is checked: every walk must start at
// its smallest corner, close, and the walks must cover all corners; otherwise the scan itself is run.
inline bool integrate(Polytope& P, const PairFrame& F, Overlap& out) {
  const int nfa = F.nfa, nv = P.nv;
  Vec3 r0 = Vec3::Zero();
  for (int i = 0; i < nv; ++i) r0 += P.x[i];
  r0 /= nv;
  for (int i = 0; i < nv; ++i) P.x[i] -= r0;
  // Corners q = 4 v + c (leaving v through slot c). succ[q]: the next corner counter-clockwise on the same face
  // (arriving at w = nbr[v][c] through slot r = rev[v][c], leave w through slot (r + 2) % 3), tabled first so
  // that the face walks below follow one load per corner.
  std::array<std::uint16_t, 4 * Polytope::kCap> succ;
  std::array<std::uint8_t, 4 * Polytope::kCap> seen;  // the corner has been walked
  std::array<std::uint16_t, kMaxPlanes + 1> starts;   // the first corner of each plane label, ascending
  static_assert(kMaxPlanes <= 64, "plane labels as bits of one word");
  std::uint64_t labels = 0;  // the labels met so far
  int ns = 0;
  for (int i = 0; i < nv; ++i)
    for (int j = 0; j < 3; ++j) {
      const int q = 4 * i + j;
      succ[q] = static_cast<std::uint16_t>(4 * P.nbr[i][j] + kLeave[P.rev[i][j]]);
      seen[q] = 0;
      const std::uint64_t bit = std::uint64_t{1} << P.face[i][j];
      starts[ns] = static_cast<std::uint16_t>(q);
      ns += (labels & bit) == 0;
      labels |= bit;
    }
  double vol6;                 // 6 V
  Vec3 mom24;                  // 24 ∫ (x − r0) dV
  Vec3 S2[3], M6[3];           // 2 Σ A_f n_f and 6 Σ A_f (c_f − r0) × n_f per kind (A, B, both)
  auto reset = [&] {
    vol6 = 0.0;
    mom24 = Vec3::Zero();
    for (int k = 0; k < 3; ++k) S2[k] = M6[k] = Vec3::Zero();
  };
  // The face from corner q0, counter-clockwise: leave v0 towards nbr[j0], then at each vertex turn as
  // VertexGraph says; its corners are marked seen. Returns the number of corners walked, or 0 if the walk did
  // not close within nv steps, met a corner already seen or one smaller than q0.
  auto face = [&](int q0) __attribute__((always_inline)) -> int {
    const int v0 = q0 >> 2, pl = P.face[v0][q0 & 3];
    const Vec3& n = F.nrm(pl);
    int clash = seen[q0];
    seen[q0] = 1;
    const Vec3& p0 = P.x[v0];
    int q = succ[q0];  // the corner at the vertex reached
    double a2 = 0.0;         // 2 A_f
    Vec3 q6 = Vec3::Zero();  // 6 A_f (c_f − r0)
    Vec3 e1 = P.x[q >> 2] - p0;
    int walked = 0;
    for (int guard = 0; guard < nv; ++guard) {
      clash |= seen[q] | (q < q0);
      seen[q] = 1;
      const int qn = succ[q];
      if ((qn >> 2) == v0) {
        walked = guard + 2;
        break;
      }
      const Vec3 e2 = P.x[qn >> 2] - p0;
      const double t = n.dot(e1.cross(e2));
      a2 += t;
      q6 += t * (e1 + e2);
      e1 = e2;
      q = qn;
    }
    q6 += (3.0 * a2) * p0;
    const double h = n.dot(p0);
    vol6 += a2 * h;
    mom24 += h * q6;
    const int kind = pl < nfa ? (F.both[pl] ? 2 : 0) : 1;
    S2[kind] += a2 * n;
    M6[kind] += q6.cross(n);
    return clash ? 0 : walked;
  };
  reset();
  int covered = 0;
  bool valid = true;
  for (int f = 0; f < ns; ++f) {
    const int w = face(starts[f]);
    valid = valid && w > 0;
    covered += w;
  }
  if (RIDGEDEM_OVERLAP_FORCE_SCAN || !valid || covered != 3 * nv) {  // not one loop per label: scan the corners
    reset();
    for (int i = 0; i < nv; ++i)
      for (int j = 0; j < 3; ++j) seen[4 * i + j] = 0;
    for (int q0 = 0; q0 < 4 * nv; ++q0)
      if ((q0 & 3) != 3 && !seen[q0]) face(q0);
  }
  const double V = vol6 / 6.0;
  if (!(V > 0.0) || !std::isfinite(V)) return false;
  const Vec3 c = mom24 / (4.0 * vol6);  // relative to r0
  const Vec3 Sa = 0.5 * S2[0] + 0.25 * S2[2];
  const Vec3 Sb = 0.5 * S2[1] + 0.25 * S2[2];
  out.volume = V;
  out.centroid = F.o + r0 + c;
  out.area_vector = Sa;
  out.moment_a = (M6[0] + 0.5 * M6[2]) / 6.0 - c.cross(Sa);
  out.moment_b = (M6[1] + 0.5 * M6[2]) / 6.0 - c.cross(Sb);
  return true;
}

}  // namespace

bool overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, Overlap& out, OverlapHint* hint) {
  return overlap(a, b, a.aabb(), b.aabb(), out, hint);
}

bool overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Aabb& box_a, const Aabb& box_b,
             Overlap& out, OverlapHint* hint) {
  out = Overlap{};
  PairFrame F;
  F.nva = a.num_vertices();
  F.nfa = a.num_faces();
  F.nfb = b.num_faces();
  if (F.nva < 4 || b.num_vertices() < 4) return false;
  if (hint_separates(a, b, hint)) return false;
  if (!set_up_frame(a, b, box_a, box_b, hint, F)) return false;
  CutPlan plan;
  if (!plan_from_hint(b, F, hint, plan)) return false;
  if (!plan.coherent && !plan_from_table(a, b, F, hint, plan)) return false;
  Polytope P;
  if (!clip_pair(a, b, F, plan, hint, P)) return false;
  if (hint) {
    hint->separating_face = -1;
    hint->first_cut = static_cast<std::int8_t>(plan.n > 0 ? plan.plane[0] : -1);
  }
  return integrate(P, F, out);
}

}  // namespace ridgedem::geometry
