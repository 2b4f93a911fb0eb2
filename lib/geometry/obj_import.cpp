// ridgedem/geometry/obj_import.cpp — OBJ parsing, noise repair and validation of convex bodies.
// See obj_import.hpp for the repair model. The half-space intersection at the end is a Sutherland–Hodgman
// clip of a bounding box by each face plane (Sutherland & Hodgman 1974, CACM 17, 32–42, applied face by face);
// intersection points on an edge are computed from the endpoints in a canonical order, so the two faces sharing
// the edge obtain bit-identical points and vertices can be identified by exact equality.
#include "geometry/obj_import.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

#include "core/error.hpp"
#include "geometry/cgal/convex_hull_3.hpp"
#include "geometry/mass_properties.hpp"

namespace ridgedem::geometry {

namespace {

struct RawFace {
  std::vector<long> index;  // 0-based global vertex indices (positive ones validated after reading)
  int line = 0;
};
struct RawObject {
  std::string name;
  int line = 0;
  std::vector<RawFace> faces;
};

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(3);
  os << x;
  return os.str();
}

// ---------------------------------------------------------------- half-space intersection
struct ClipFace {
  int plane = -1;  // index into the plane list; < 0 for the starting box
  std::vector<Vec3> loop;
};

bool lex_less(const Vec3& a, const Vec3& b) {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

// Point where the segment a–b meets n·x = d; the endpoints are put in a canonical order first so that both faces
// sharing the edge compute the same bits.
Vec3 edge_cut(const Vec3& a, const Vec3& b, const Vec3& n, double d) {
  const Vec3& p = lex_less(a, b) ? a : b;
  const Vec3& q = lex_less(a, b) ? b : a;
  const double sp = n.dot(p) - d, sq = n.dot(q) - d;
  const double t = sp / (sp - sq);
  return p + t * (q - p);
}

// Clips the closed convex face set by n·x <= d and closes the cut with a cap face of id `pid`.
void clip_faces(std::vector<ClipFace>& faces, const Vec3& n, double d, int pid, double eps) {
  std::vector<ClipFace> out;
  out.reserve(faces.size() + 1);
  std::vector<Vec3> cap;
  for (const ClipFace& f : faces) {
    const int m = static_cast<int>(f.loop.size());
    std::vector<double> s(m);
    bool any_out = false, any_in = false;
    for (int k = 0; k < m; ++k) {
      s[k] = n.dot(f.loop[k]) - d;
      any_out |= s[k] > eps;
      any_in |= s[k] < -eps;
    }
    for (int k = 0; k < m; ++k)
      if (std::abs(s[k]) <= eps) cap.push_back(f.loop[k]);
    if (!any_out) {
      out.push_back(f);
      continue;
    }
    if (!any_in) continue;
    ClipFace g{f.plane, {}};
    for (int k = 0; k < m; ++k) {
      const int k1 = (k + 1) % m;
      const bool a_out = s[k] > eps, b_out = s[k1] > eps;
      const bool a_in = s[k] < -eps, b_in = s[k1] < -eps;
      if (!a_out) g.loop.push_back(f.loop[k]);
      if ((a_in && b_out) || (a_out && b_in)) {
        const Vec3 c = edge_cut(f.loop[k], f.loop[k1], n, d);
        g.loop.push_back(c);
        cap.push_back(c);
      }
    }
    if (g.loop.size() >= 3) out.push_back(std::move(g));
  }
  // Cap: distinct points ordered counter-clockwise about n (outward), i.e. counter-clockwise seen from outside.
  std::sort(cap.begin(), cap.end(), lex_less);
  cap.erase(std::unique(cap.begin(), cap.end()), cap.end());
  if (cap.size() >= 3) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : cap) c += p;
    c /= static_cast<double>(cap.size());
    const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
    std::vector<std::pair<double, Vec3>> ang;
    for (const Vec3& p : cap) ang.emplace_back(std::atan2((p - c).dot(v), (p - c).dot(u)), p);
    std::sort(ang.begin(), ang.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    ClipFace g{pid, {}};
    for (const auto& a : ang) g.loop.push_back(a.second);
    out.push_back(std::move(g));
  }
  faces = std::move(out);
}

std::vector<ClipFace> intersect_halfspaces(const std::vector<Vec3>& n, const std::vector<double>& d,
                                           const std::vector<char>& active, const Vec3& lo, const Vec3& hi,
                                           double eps) {
  const Vec3 v[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
                     {lo.x(), hi.y(), lo.z()}, {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                     {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
  const int box[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  std::vector<ClipFace> faces;
  for (int f = 0; f < 6; ++f) faces.push_back({-1 - f, {v[box[f][0]], v[box[f][1]], v[box[f][2]], v[box[f][3]]}});
  for (std::size_t p = 0; p < n.size(); ++p)
    if (active[p]) clip_faces(faces, n[p], d[p], static_cast<int>(p), eps);
  return faces;
}

// ---------------------------------------------------------------- per-body repair
double signed_volume(const std::vector<Vec3>& x, const std::vector<std::vector<int>>& faces, const Vec3& r) {
  double v = 0.0;
  for (const auto& f : faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      v += (x[f[0]] - r).dot((x[f[k]] - r).cross(x[f[k + 1]] - r));
  return v / 6.0;
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// What the steps of build_body share: the object's label (for messages), its vertices in local numbering
// (order of first use), their box and size D, and after merging the merged vertices and the face loops.
struct BodyInput {
  std::string label;
  const std::vector<int>* vert_line = nullptr;  // OBJ line of each global vertex
  std::map<long, int> local;                    // global vertex index -> local
  std::vector<long> global;                     // local -> global
  std::vector<Vec3> x;                          // local vertices
  Aabb box;
  double D = 0.0;                               // box diagonal [m]
  std::vector<Vec3> xm;                         // merged vertices
  std::vector<int> first_of;                    // a representative input vertex per merged one (for messages)
  std::vector<int> merged_of;                   // local vertex -> merged
  std::vector<std::vector<int>> faces, faces_orig;  // merged and original (pre-merge) local vertex loops
  std::vector<int> face_line;
  int degenerate = 0;

  [[noreturn]] void fail(const std::string& defect) const { throw GeometryError(label + ": " + defect); }
  std::string vname(int m) const {
    const long g = global[first_of[m]];
    return "vertex " + std::to_string(g + 1) + " (line " + std::to_string((*vert_line)[g]) + ")";
  }
};

// The object's vertices in local numbering and its size.
void gather_vertices(const RawObject& obj, const std::vector<Vec3>& verts, BodyInput& B, ImportedBody& body) {
  for (const RawFace& f : obj.faces)
    for (long g : f.index)
      if (B.local.emplace(g, static_cast<int>(B.global.size())).second) B.global.push_back(g);
  const int nv = static_cast<int>(B.global.size());
  body.input_vertices = nv;
  B.x.resize(nv);
  for (int i = 0; i < nv; ++i) B.box.expand(B.x[i] = verts[B.global[i]]);
  B.D = (B.box.hi - B.box.lo).norm();
  if (!(B.D > 0.0)) B.fail("zero volume (all vertices coincide)");
}

// 1. Merge near-duplicate vertices and rewrite the faces over the merged ones (degenerate faces dropped).
void merge_vertices(const RawObject& obj, const ObjImportOptions& opt, BodyInput& B, ImportedBody& body) {
  const int nv = static_cast<int>(B.global.size());
  // Union–find over all pairs (bodies have tens of vertices).
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  const double merge2 = std::pow(opt.merge_rel * B.D, 2);
  for (int i = 0; i < nv; ++i)
    for (int j = i + 1; j < nv; ++j)
      if ((B.x[i] - B.x[j]).squaredNorm() <= merge2) parent[find_root(parent, j)] = find_root(parent, i);
  std::vector<int> rep(nv, -1), count;
  for (int i = 0; i < nv; ++i) {
    const int r = find_root(parent, i);
    if (rep[r] < 0) {
      rep[r] = static_cast<int>(B.xm.size());
      B.xm.push_back(Vec3::Zero());
      count.push_back(0);
      B.first_of.push_back(i);
    }
    B.xm[rep[r]] += B.x[i];
    ++count[rep[r]];
  }
  for (std::size_t k = 0; k < B.xm.size(); ++k) B.xm[k] /= count[k];
  B.merged_of.assign(nv, 0);
  for (int i = 0; i < nv; ++i) B.merged_of[i] = rep[find_root(parent, i)];
  body.merged_vertices = nv - static_cast<int>(B.xm.size());
  for (const RawFace& f : obj.faces) {
    std::vector<int> loop, orig;
    for (long g : f.index) orig.push_back(B.local.at(g));
    for (long g : f.index) {
      const int m = B.merged_of[B.local.at(g)];
      if (loop.empty() || loop.back() != m) loop.push_back(m);
    }
    while (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
    if (loop.size() < 3) {
      ++B.degenerate;
      continue;
    }
    B.faces.push_back(std::move(loop));
    B.faces_orig.push_back(std::move(orig));
    B.face_line.push_back(f.line);
  }
  if (B.faces.size() < 4) B.fail("fewer than 4 non-degenerate faces (zero volume)");
}

// 2. The surface is closed, consistently wound and nowhere folded beyond the tolerance.
void check_surface(const ObjImportOptions& opt, const BodyInput& B) {
  // Closed and consistently wound: every directed edge is matched by its reverse.
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (std::size_t f = 0; f < B.faces.size(); ++f)
    for (std::size_t k = 0; k < B.faces[f].size(); ++k)
      edge_faces[{B.faces[f][k], B.faces[f][(k + 1) % B.faces[f].size()]}].push_back(static_cast<int>(f));
  for (const auto& [e, fs] : edge_faces) {
    const auto it = edge_faces.find({e.second, e.first});
    const std::size_t rev = it == edge_faces.end() ? 0 : it->second.size();
    if (rev == fs.size()) continue;
    const std::string edge = "edge " + B.vname(e.first) + " – " + B.vname(e.second);
    if (rev == 0 && fs.size() == 1)
      B.fail("open surface: " + edge + " belongs only to the face on line " + std::to_string(B.face_line[fs[0]]));
    if (rev == 0)
      B.fail("inconsistent winding: " + edge + " is traversed in the same direction by the faces on lines " +
           std::to_string(B.face_line[fs[0]]) + " and " + std::to_string(B.face_line[fs[1]]));
    B.fail("non-manifold surface: " + edge + " is used by " + std::to_string(fs.size() + rev) + " face sides");
  }

  // A face folded beyond the tolerance is a local non-convexity (or an ambiguous shape): refuse it.
  for (std::size_t f = 0; f < B.faces.size(); ++f) {
    Vec3 a = Vec3::Zero(), c = Vec3::Zero();
    for (std::size_t k = 0; k < B.faces[f].size(); ++k) {
      a += B.xm[B.faces[f][k]].cross(B.xm[B.faces[f][(k + 1) % B.faces[f].size()]]);
      c += B.xm[B.faces[f][k]];
    }
    if (!(a.norm() > 0.0)) continue;  // zero-area sliver: contributes nothing, dropped by the rebuild
    c /= static_cast<double>(B.faces[f].size());
    const Vec3 n = a.normalized();
    for (int m : B.faces[f]) {
      const double off = std::abs(n.dot(B.xm[m] - c));
      if (off > opt.convex_rel * B.D)
        B.fail("non-convex: the face on line " + std::to_string(B.face_line[f]) + " is folded (" + B.vname(m) + " lies " +
             fmt(off / B.D) + " body sizes off its plane, tolerance " + fmt(opt.convex_rel) + ")");
    }
  }

}

// The convex hull of the merged vertices: triangles with their unit normals, offsets and areas, and its volume.
struct Hull {
  std::vector<std::array<int, 3>> tri;
  std::vector<Vec3> tn;
  std::vector<double> td, ta;
  double volume = 0.0;
};

// 3. Convex hull (exact predicates) and the deviation of the surface from it.
Hull convex_hull_check(const ObjImportOptions& opt, const BodyInput& B, ImportedBody& body) {
  const auto hull = cgal::convex_hull_triangles(B.xm);
  if (hull.empty()) B.fail("zero volume (all vertices are coplanar)");
  Vec3 ref = Vec3::Zero();
  for (const Vec3& p : B.xm) ref += p;
  ref /= static_cast<double>(B.xm.size());
  std::vector<std::vector<int>> hull_faces;
  for (const auto& t : hull) hull_faces.push_back({t[0], t[1], t[2]});
  const double v_hull = signed_volume(B.xm, hull_faces, ref);
  if (!(v_hull > 0.0)) B.fail("zero volume");
  double v_mesh = signed_volume(B.xm, B.faces, ref);
  if (v_mesh < 0.0) {
    body.reoriented = true;
    v_mesh = -v_mesh;
  }
  std::vector<Vec3> tn(hull.size());
  std::vector<double> td(hull.size()), ta(hull.size());
  for (std::size_t t = 0; t < hull.size(); ++t) {
    const Vec3 a = (B.xm[hull[t][1]] - B.xm[hull[t][0]]).cross(B.xm[hull[t][2]] - B.xm[hull[t][0]]);
    ta[t] = 0.5 * a.norm();
    tn[t] = a.normalized();
    td[t] = tn[t].dot(B.xm[hull[t][0]]);
  }
  double depth_max = 0.0;
  int deepest = 0;
  for (std::size_t i = 0; i < B.xm.size(); ++i) {
    double depth = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < hull.size(); ++t)
      if (ta[t] > 0.0) depth = std::min(depth, std::max(0.0, td[t] - tn[t].dot(B.xm[i])));
    if (depth > depth_max) {
      depth_max = depth;
      deepest = static_cast<int>(i);
    }
  }
  body.hull_deviation = depth_max / B.D;
  if (depth_max > opt.convex_rel * B.D)
    B.fail("non-convex: " + B.vname(deepest) + " lies " + fmt(depth_max / B.D) +
         " body sizes inside the convex hull (tolerance " + fmt(opt.convex_rel) + ")");
  const double deficit = (v_hull - v_mesh) / v_hull;
  if (deficit > opt.convex_rel)
    B.fail("non-convex: the surface encloses " + fmt(100 * deficit) + " % less volume than its convex hull (tolerance " +
         fmt(100 * opt.convex_rel) + " %)");
  if (-deficit > opt.convex_rel)
    B.fail("self-overlapping surface: encloses " + fmt(-100 * deficit) + " % more volume than its convex hull");
  return {hull, tn, td, ta, v_hull};
}

// 4. The face planes: hull triangles grouped into near-coplanar faces, each plane fitted to the input faces it
// absorbed, in a canonical order.
void face_planes(const Hull& H, const ObjImportOptions& opt, const BodyInput& B, const ImportedBody& body,
                 std::vector<Vec3>& pn, std::vector<double>& pd) {
  const auto& hull = H.tri;
  const auto& tn = H.tn;
  const auto& ta = H.ta;
  // Region growing over the hull triangles, largest triangles seeding first.
  std::map<std::pair<int, int>, int> tri_of_edge;
  for (std::size_t t = 0; t < hull.size(); ++t)
    for (int k = 0; k < 3; ++k) tri_of_edge[{hull[t][k], hull[t][(k + 1) % 3]}] = static_cast<int>(t);
  std::vector<int> order(hull.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return ta[a] > ta[b]; });
  std::vector<int> group(hull.size(), -1);
  std::vector<int> face_group(B.faces.size(), -1);
  std::vector<int> first_member;  // per group: smallest input face it absorbed (INT_MAX: none)
  const double coplanar = opt.coplanar_rel * B.D;
  for (int seed : order) {
    if (group[seed] >= 0) continue;
    const int gid = static_cast<int>(pn.size());
    Vec3 area_vec = Vec3::Zero(), moment = Vec3::Zero();
    double area = 0.0;
    std::vector<int> queue{seed};
    group[seed] = gid;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int t = queue[q];
      const Vec3 c = (B.xm[hull[t][0]] + B.xm[hull[t][1]] + B.xm[hull[t][2]]) / 3.0;
      area_vec += ta[t] * tn[t];
      moment += ta[t] * c;
      area += ta[t];
      const Vec3 n = area_vec.normalized();
      const double d = n.dot(moment / area);
      for (int k = 0; k < 3; ++k) {
        const int u = tri_of_edge.at({hull[t][(k + 1) % 3], hull[t][k]});
        if (group[u] >= 0) continue;
        bool flat = tn[u].dot(n) > 0.0;
        for (int j = 0; j < 3 && flat; ++j) flat = std::abs(n.dot(B.xm[hull[u][j]]) - d) <= coplanar;
        if (flat) {
          group[u] = gid;
          queue.push_back(u);
        }
      }
    }
    // Plane of the group from the input faces it absorbed, with their original (pre-merge) vertices: Newell normal
    // and offset through the mean of the vertices. Neither the hull triangles (the hull of noisy coplanar points
    // bulges outward: it picks the outer diagonals) nor merged vertices (a genuine short edge merged shifts the
    // faces that hold only one of its ends) would give an unbiased plane.
    const Vec3 n0 = area_vec.normalized();
    std::vector<int> vs;
    for (int t : queue) vs.insert(vs.end(), hull[t].begin(), hull[t].end());
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    Vec3 newell = Vec3::Zero();
    std::vector<int> members;
    for (std::size_t f = 0; f < B.faces.size(); ++f) {
      if (face_group[f] >= 0) continue;
      bool inside = true;
      for (int m : B.faces[f]) inside = inside && std::binary_search(vs.begin(), vs.end(), m);
      if (!inside) continue;
      Vec3 nf = Vec3::Zero();
      const auto& o = B.faces_orig[f];
      for (std::size_t k = 0; k < o.size(); ++k) nf += B.x[o[k]].cross(B.x[o[(k + 1) % o.size()]]);
      if (body.reoriented) nf = -nf;
      if (!(nf.dot(n0) > 0.9 * nf.norm())) continue;
      face_group[f] = gid;
      newell += nf;
      members.push_back(static_cast<int>(f));
    }
    if (members.empty()) {  // no input face maps onto this group: fall back to the hull triangles
      pn.push_back(n0);
      pd.push_back(n0.dot(moment / area));
      first_member.push_back(std::numeric_limits<int>::max());
      continue;
    }
    first_member.push_back(*std::min_element(members.begin(), members.end()));
    const Vec3 n = newell.normalized();
    double dsum = 0.0;
    int cnt = 0;
    for (int f : members)
      for (int i : B.faces_orig[f]) {
        dsum += n.dot(B.x[i]);
        ++cnt;
      }
    pn.push_back(n);
    pd.push_back(dsum / cnt);
  }

  // Canonical plane order. CGAL's hull returns its triangles in an order (and, for coplanar points, a
  // triangulation) that differs from call to call, so the region growing above meets the groups in a varying
  // order. The planes of groups with input faces come from those faces alone (Newell), so ordering the groups by
  // their smallest input face (then by normal, for hull-only groups) makes the rebuild below, and with it every
  // vertex, face and round-off of the imported shape, the same on every call.
  {
    std::vector<int> perm(pn.size());
    std::iota(perm.begin(), perm.end(), 0);
    std::sort(perm.begin(), perm.end(), [&](int a, int b) {
      if (first_member[a] != first_member[b]) return first_member[a] < first_member[b];
      return std::lexicographical_compare(pn[a].data(), pn[a].data() + 3, pn[b].data(), pn[b].data() + 3);
    });
    std::vector<Vec3> pn2;
    std::vector<double> pd2;
    for (int g : perm) {
      pn2.push_back(pn[g]);
      pd2.push_back(pd[g]);
    }
    pn.swap(pn2);
    pd.swap(pd2);
  }

}

// 5. Exact rebuild as the intersection of the face half-spaces; drop slivers and repeat; the final checks.
void rebuild(const std::vector<Vec3>& pn, const std::vector<double>& pd, double v_hull, const ObjImportOptions& opt,
             const BodyInput& B, ImportedBody& body) {
  std::vector<char> active(pn.size(), 1);
  const Vec3 lo = B.box.lo - Vec3::Constant(B.D), hi = B.box.hi + Vec3::Constant(B.D);
  const double eps = 1e-12 * B.D;
  std::vector<ClipFace> cut;
  int slivers = 0;
  for (std::size_t pass = 0; pass <= pn.size(); ++pass) {
    cut = intersect_halfspaces(pn, pd, active, lo, hi, eps);
    bool dropped = false;
    for (const ClipFace& f : cut) {
      if (f.plane < 0) B.fail("internal: face planes do not bound the hull");
      Vec3 a = Vec3::Zero();
      double perimeter = 0.0;
      for (std::size_t k = 0; k < f.loop.size(); ++k) {
        a += f.loop[k].cross(f.loop[(k + 1) % f.loop.size()]);
        perimeter += (f.loop[(k + 1) % f.loop.size()] - f.loop[k]).norm();
      }
      const double width = a.norm() / perimeter;  // 2·area/perimeter with |a| = 2·area
      if (width < opt.sliver_rel * B.D) {
        active[f.plane] = 0;
        ++slivers;
        dropped = true;
      }
    }
    if (!dropped) break;
  }

  std::vector<Vec3> out_v;
  std::map<std::array<double, 3>, int> vid;
  std::vector<std::vector<int>> out_f;
  for (const ClipFace& f : cut) {
    std::vector<int> loop;
    for (const Vec3& p : f.loop) {
      const auto [it, fresh] = vid.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, static_cast<int>(out_v.size()));
      if (fresh) out_v.push_back(p);
      loop.push_back(it->second);
    }
    out_f.push_back(std::move(loop));
  }
  if (static_cast<int>(out_v.size()) > ConvexPolyhedron::kMaxVertices ||
      static_cast<int>(out_f.size()) > ConvexPolyhedron::kMaxFaces)
    B.fail("over capacity: the repaired body has " + std::to_string(out_v.size()) + " vertices and " +
         std::to_string(out_f.size()) + " faces (capacity " + std::to_string(ConvexPolyhedron::kMaxVertices) + " / " +
         std::to_string(ConvexPolyhedron::kMaxFaces) + ")");
  body.shape = ConvexPolyhedron::from_faces(out_v, out_f, B.label);
  body.volume = volume(body.shape);
  body.dropped_faces = B.degenerate + slivers;
  body.merged_faces = std::max(0, body.input_faces - body.dropped_faces - static_cast<int>(out_f.size()));
  if (std::abs(body.volume - v_hull) > opt.convex_rel * v_hull)
    B.fail("repair changed the volume by " + fmt(100 * (body.volume - v_hull) / v_hull) + " % (tolerance " +
         fmt(100 * opt.convex_rel) + " %)");
}

ImportedBody build_body(const RawObject& obj, const std::vector<Vec3>& verts, const std::vector<int>& vert_line,
                        const ObjImportOptions& opt, const std::string& source) {
  BodyInput B;
  B.label = source + ": object '" + obj.name + "' (line " + std::to_string(obj.line) + ")";
  B.vert_line = &vert_line;
  ImportedBody body;
  body.name = obj.name;
  body.line = obj.line;
  body.input_faces = static_cast<int>(obj.faces.size());
  if (obj.faces.empty()) B.fail("has no faces");
  gather_vertices(obj, verts, B, body);
  merge_vertices(obj, opt, B, body);
  check_surface(opt, B);
  const Hull hull = convex_hull_check(opt, B, body);
  std::vector<Vec3> pn;
  std::vector<double> pd;
  face_planes(hull, opt, B, body, pn, pd);
  rebuild(pn, pd, hull.volume, opt, B, body);
  return body;
}

// ---------------------------------------------------------------- parsing
std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Splits on blanks into at most `out` tokens.
void split(std::string_view s, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
}

}  // namespace

std::vector<ImportedBody> import_obj(std::istream& in, const ObjImportOptions& options, const std::string& source) {
  std::vector<Vec3> verts;
  std::vector<int> vert_line;
  std::vector<RawObject> objects;
  std::string line;
  std::vector<std::string_view> tok;
  int lineno = 0;
  auto where = [&](const RawObject* o) {
    std::string s = source + ": ";
    if (o) s += "object '" + o->name + "' (line " + std::to_string(o->line) + "), ";
    return s + "line " + std::to_string(lineno) + ": ";
  };
  while (std::getline(in, line)) {
    ++lineno;
    std::string_view s = line;
    if (const auto h = s.find('#'); h != std::string_view::npos) s = s.substr(0, h);
    s = trim(s);
    if (s.empty()) continue;
    split(s, tok);
    if (tok[0] == "v") {
      if (tok.size() < 4) throw GeometryError(where(objects.empty() ? nullptr : &objects.back()) +
                                              "vertex needs three coordinates");
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        const std::string t(tok[k + 1]);
        char* end = nullptr;
        p[k] = std::strtod(t.c_str(), &end);
        if (end != t.c_str() + t.size() || !std::isfinite(p[k]))
          throw GeometryError(where(objects.empty() ? nullptr : &objects.back()) + "bad vertex coordinate '" + t +
                              "'");
      }
      verts.push_back(p);
      vert_line.push_back(lineno);
    } else if (tok[0] == "o") {
      RawObject o;
      o.name = tok.size() > 1 ? std::string(trim(s.substr(1))) : "object" + std::to_string(objects.size());
      o.line = lineno;
      objects.push_back(std::move(o));
    } else if (tok[0] == "f") {
      if (objects.empty()) objects.push_back({"object0", 0, {}});
      RawObject& o = objects.back();
      RawFace f;
      f.line = lineno;
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const std::string_view t = tok[k].substr(0, tok[k].find('/'));
        long idx = 0;
        const auto r = std::from_chars(t.data(), t.data() + t.size(), idx);
        if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
          throw GeometryError(where(&o) + "missing or malformed vertex index '" + std::string(tok[k]) + "'");
        if (idx == 0) throw GeometryError(where(&o) + "vertex index 0 (OBJ indices start at 1)");
        if (idx < 0) {
          idx += static_cast<long>(verts.size());
          if (idx < 0)
            throw GeometryError(where(&o) + "relative vertex index " + std::string(tok[k]) + " refers to a missing vertex (" +
                                std::to_string(verts.size()) + " read so far)");
        } else {
          idx -= 1;
        }
        f.index.push_back(idx);
      }
      o.faces.push_back(std::move(f));
    }
  }
  if (in.bad()) throw GeometryError(source + ": read error");
  // Positive indices may refer forward; resolve them against the complete vertex list.
  for (const RawObject& o : objects)
    for (const RawFace& f : o.faces)
      for (long g : f.index)
        if (g >= static_cast<long>(verts.size())) {
          lineno = f.line;
          throw GeometryError(where(&o) + "face refers to missing vertex " + std::to_string(g + 1) + " (the file has " +
                              std::to_string(verts.size()) + ")");
        }
  std::vector<ImportedBody> bodies;
  bodies.reserve(objects.size());
  for (const RawObject& o : objects) bodies.push_back(build_body(o, verts, vert_line, options, source));
  return bodies;
}

std::vector<ImportedBody> import_obj_file(const std::string& path, const ObjImportOptions& options) {
  std::ifstream in(path);
  if (!in) throw GeometryError(path + ": cannot open");
  return import_obj(in, options, path);
}

}  // namespace ridgedem::geometry
