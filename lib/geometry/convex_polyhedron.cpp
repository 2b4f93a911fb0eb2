// ridgedem/geometry/convex_polyhedron.cpp — construction, validation and posing of ConvexPolyhedron.
#include "geometry/convex_polyhedron.hpp"

#include <atomic>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/error.hpp"

namespace ridgedem::geometry {

namespace {
// Planarity/convexity tolerance relative to the body diameter. 1e-9 is far above double round-off on
// vertex coordinates (~1e-16 relative) and far below any physical feature of a particle.
constexpr double kRelTol = 1e-9;
}  // namespace

ConvexPolyhedron ConvexPolyhedron::from_faces(std::span<const Vec3> vertices,
                                              const std::vector<std::vector<int>>& faces,
                                              const std::string& name) {
  ConvexPolyhedron p;
  if (vertices.size() < 4)
    throw GeometryError(name + ": needs at least 4 vertices, got " + std::to_string(vertices.size()));
  if (vertices.size() > static_cast<std::size_t>(kMaxVertices))
    throw GeometryError(name + ": " + std::to_string(vertices.size()) + " vertices exceed the capacity of " +
                        std::to_string(kMaxVertices));
  if (faces.size() < 4) throw GeometryError(name + ": needs at least 4 faces, got " + std::to_string(faces.size()));
  if (faces.size() > static_cast<std::size_t>(kMaxFaces))
    throw GeometryError(name + ": " + std::to_string(faces.size()) + " faces exceed the capacity of " +
                        std::to_string(kMaxFaces));
  p.n_vertices_ = static_cast<int>(vertices.size());
  for (int i = 0; i < p.n_vertices_; ++i) p.vertices_[i] = vertices[i];
  int k = 0;
  p.n_faces_ = static_cast<int>(faces.size());
  for (int f = 0; f < p.n_faces_; ++f) {
    if (faces[f].size() < 3) throw GeometryError(name + ": face " + std::to_string(f) + " has fewer than 3 vertices");
    p.face_begin_[f] = static_cast<std::uint16_t>(k);
    for (int vi : faces[f]) {
      if (vi < 0 || vi >= p.n_vertices_)
        throw GeometryError(name + ": face " + std::to_string(f) + " refers to missing vertex " + std::to_string(vi));
      if (k >= kMaxFaceIndices)
        throw GeometryError(name + ": face-vertex entries exceed the capacity of " + std::to_string(kMaxFaceIndices));
      p.face_index_[k++] = static_cast<std::uint8_t>(vi);
    }
  }
  p.face_begin_[p.n_faces_] = static_cast<std::uint16_t>(k);
  p.recompute_planes();

  // Validation: every vertex on or behind every plane (convexity + outward orientation), every face planar.
  const double tol = kRelTol * p.diameter();
  for (int f = 0; f < p.n_faces_; ++f) {
    for (int i = 0; i < p.n_vertices_; ++i) {
      if (p.plane_distance(f, p.vertices_[i]) > tol) {
        std::ostringstream os;
        os << name << ": not convex or faces not oriented outward (vertex " << i << " lies "
           << p.plane_distance(f, p.vertices_[i]) << " m outside face " << f << ")";
        throw GeometryError(os.str());
      }
    }
    for (int j = 0; j < p.face_size(f); ++j) {
      if (std::abs(p.plane_distance(f, p.vertices_[p.face_vertex(f, j)])) > tol)
        throw GeometryError(name + ": face " + std::to_string(f) + " is not planar");
    }
  }
  // Closedness: every directed edge appears exactly once and its reverse exactly once.
  for (int f = 0; f < p.n_faces_; ++f) {
    for (int j = 0; j < p.face_size(f); ++j) {
      const int a = p.face_vertex(f, j), b = p.face_vertex(f, (j + 1) % p.face_size(f));
      int fwd = 0, rev = 0;
      for (int g = 0; g < p.n_faces_; ++g)
        for (int m = 0; m < p.face_size(g); ++m) {
          const int c = p.face_vertex(g, m), d = p.face_vertex(g, (m + 1) % p.face_size(g));
          fwd += (c == a && d == b);
          rev += (c == b && d == a);
        }
      if (fwd != 1 || rev != 1)
        throw GeometryError(name + ": surface is not closed (edge " + std::to_string(a) + "-" + std::to_string(b) +
                            " is shared by " + std::to_string(fwd + rev) + " face sides, expected 2)");
    }
  }
  p.build_graph(name);
  static std::atomic<std::uint64_t> next_topology{1};  // only compared for equality: no effect on results
  p.topology_id_ = next_topology.fetch_add(1, std::memory_order_relaxed);
  return p;
}

// Each face loop … p → v → q … (counter-clockwise from outside) puts face f between q and p around v, q first
// (VertexGraph convention: around v, counter-clockwise, face[j] lies between nbr[j] and nbr[j+1]). Chaining
// these corners orders v's neighbours u_0 … u_{d−1} with faces f_0 … f_{d−1} (f_j between u_j and u_{j+1}).
// A vertex of degree d > 3 becomes the chain c_1 … c_{d−2}:
//   c_1 = (u_0, u_1, c_2) with faces (f_0, f_1, f_{d−1}),
//   c_k = (c_{k−1}, u_k, c_{k+1}) with faces (f_{k−1}, f_k, f_{d−1}) for 1 < k < d − 2,
//   c_{d−2} = (c_{d−3}, u_{d−2}, u_{d−1}) with faces (f_{d−3}, f_{d−2}, f_{d−1}),
// whose zero-length edges lie between f_k and f_{d−1}. A neighbour u is then the graph vertex of u that owns
// the edge back to v.
void ConvexPolyhedron::build_graph(const std::string& name) {
  const int nv = n_vertices_;
  std::vector<std::vector<std::array<int, 3>>> corners(nv);  // per vertex: (q, p, f)
  for (int f = 0; f < n_faces_; ++f) {
    const int m = face_size(f);
    for (int k = 0; k < m; ++k)
      corners[face_vertex(f, k)].push_back(
          {face_vertex(f, (k + 1) % m), face_vertex(f, (k + m - 1) % m), f});
  }
  std::vector<int> owner(static_cast<std::size_t>(nv) * nv, -1);  // owner[v·nv + u]: graph vertex of v on edge v–u
  std::vector<std::array<int, 3>> gn, gf;                         // neighbours as polyhedron vertices for now
  std::vector<int> gv;
  for (int v = 0; v < nv; ++v) {
    const auto& c = corners[v];
    const int d = static_cast<int>(c.size());
    if (d < 3) throw GeometryError(name + ": vertex " + std::to_string(v) + " lies on fewer than 3 faces");
    std::vector<int> u(d), fu(d);
    std::vector<bool> used(d, false);
    u[0] = c[0][0];
    fu[0] = c[0][2];
    int next = c[0][1];
    used[0] = true;
    for (int j = 1; j < d; ++j) {
      int found = -1;
      for (int k = 0; k < d && found < 0; ++k)
        if (!used[k] && c[k][0] == next) found = k;
      if (found < 0) throw GeometryError(name + ": the faces around vertex " + std::to_string(v) + " do not close");
      used[found] = true;
      u[j] = c[found][0];
      fu[j] = c[found][2];
      next = c[found][1];
    }
    if (next != u[0]) throw GeometryError(name + ": the faces around vertex " + std::to_string(v) + " do not close");
    const int base = static_cast<int>(gn.size());
    if (d == 3) {
      gn.push_back({u[0], u[1], u[2]});
      gf.push_back({fu[0], fu[1], fu[2]});
      gv.push_back(v);
      for (int j = 0; j < 3; ++j) owner[v * nv + u[j]] = base;
      continue;
    }
    // Chain members refer to each other as −1 − (graph index).
    for (int k = 1; k <= d - 2; ++k) {
      std::array<int, 3> nb, fc;
      if (k == 1) {
        nb = {u[0], u[1], -1 - (base + 1)};
        fc = {fu[0], fu[1], fu[d - 1]};
        owner[v * nv + u[0]] = owner[v * nv + u[1]] = base;
      } else if (k == d - 2) {
        nb = {-1 - (base + k - 2), u[d - 2], u[d - 1]};
        fc = {fu[d - 3], fu[d - 2], fu[d - 1]};
        owner[v * nv + u[d - 2]] = owner[v * nv + u[d - 1]] = base + k - 1;
      } else {
        nb = {-1 - (base + k - 2), u[k], -1 - (base + k)};
        fc = {fu[k - 1], fu[k], fu[d - 1]};
        owner[v * nv + u[k]] = base + k - 1;
      }
      gn.push_back(nb);
      gf.push_back(fc);
      gv.push_back(v);
    }
  }
  const int n = static_cast<int>(gn.size());
  if (n != 2 * n_faces_ - 4 || n > VertexGraph::kMax)
    throw GeometryError(name + ": surface graph has " + std::to_string(n) + " simple vertices, expected 2F - 4 = " +
                        std::to_string(2 * n_faces_ - 4) + " (not a closed polyhedron of genus 0)");
  graph_ = VertexGraph{};
  graph_.n = n;
  for (int i = 0; i < n; ++i) {
    graph_.vertex[i] = static_cast<std::uint8_t>(gv[i]);
    for (int j = 0; j < 3; ++j) {
      int t = gn[i][j];
      t = t < 0 ? -1 - t : owner[t * nv + gv[i]];
      if (t < 0) throw GeometryError(name + ": inconsistent edge at vertex " + std::to_string(gv[i]));
      graph_.nbr[i][j] = static_cast<std::uint8_t>(t);
      graph_.face[i][j] = static_cast<std::uint8_t>(gf[i][j]);
    }
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j) {
      const auto& m = graph_.nbr[graph_.nbr[i][j]];
      const int r = m[0] == i ? 0 : (m[1] == i ? 1 : (m[2] == i ? 2 : -1));
      if (r < 0) throw GeometryError(name + ": surface graph is not symmetric at vertex " + std::to_string(gv[i]));
      graph_.rev[i][j] = static_cast<std::uint8_t>(r);
    }
}

void ConvexPolyhedron::recompute_planes() {
  for (int f = 0; f < n_faces_; ++f) {
    // Newell's method: robust normal of a (nearly) planar polygon, magnitude = twice the area.
    Vec3 n = Vec3::Zero(), c = Vec3::Zero();
    const int m = face_size(f);
    for (int j = 0; j < m; ++j) {
      const Vec3& a = vertices_[face_vertex(f, j)];
      const Vec3& b = vertices_[face_vertex(f, (j + 1) % m)];
      n += a.cross(b);
      c += a;
    }
    c /= m;
    const double len = n.norm();
    if (!(len > 0.0)) throw GeometryError("face " + std::to_string(f) + " has zero area");
    normals_[f] = n / len;
    offsets_[f] = normals_[f].dot(c);
  }
}

ConvexPolyhedron ConvexPolyhedron::box(const Vec3& h) {
  const Vec3 v[8] = {{-h.x(), -h.y(), -h.z()}, {h.x(), -h.y(), -h.z()}, {h.x(), h.y(), -h.z()},
                     {-h.x(), h.y(), -h.z()},  {-h.x(), -h.y(), h.z()}, {h.x(), -h.y(), h.z()},
                     {h.x(), h.y(), h.z()},    {-h.x(), h.y(), h.z()}};
  const std::vector<std::vector<int>> f = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                           {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  if (!(h.minCoeff() > 0.0)) throw GeometryError("box: half extents must be positive");
  return from_faces(std::span<const Vec3>(v, 8), f, "box");
}

ConvexPolyhedron ConvexPolyhedron::prism(std::span<const Vec2> poly, double z0, double z1) {
  const int n = static_cast<int>(poly.size());
  if (n < 3) throw GeometryError("prism: polygon needs at least 3 vertices");
  if (!(z1 > z0)) throw GeometryError("prism: z1 must exceed z0");
  std::vector<Vec3> v;
  v.reserve(2 * n);
  for (int i = 0; i < n; ++i) v.emplace_back(poly[i].x(), poly[i].y(), z0);
  for (int i = 0; i < n; ++i) v.emplace_back(poly[i].x(), poly[i].y(), z1);
  std::vector<std::vector<int>> f;
  std::vector<int> bottom, top;
  for (int i = n - 1; i >= 0; --i) bottom.push_back(i);
  for (int i = 0; i < n; ++i) top.push_back(n + i);
  f.push_back(bottom);
  f.push_back(top);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    f.push_back({i, j, n + j, n + i});
  }
  return from_faces(v, f, "prism");
}

namespace {
/// R v evaluated on its own, so that transform_into and rotate_into + place_rotated_into round alike.
inline Vec3 rotated(const Mat3& R, const Vec3& v) {
  const Vec3 r = R * v;
  return r;
}
}  // namespace

void ConvexPolyhedron::share_topology(ConvexPolyhedron& out) const {
  if (out.topology_id_ != topology_id_ || topology_id_ == 0) {
    out.face_begin_ = face_begin_;
    out.face_index_ = face_index_;
    out.graph_ = graph_;
    out.topology_id_ = topology_id_;
  }
}

void ConvexPolyhedron::transform_into(const Pose& pose, ConvexPolyhedron& out, Aabb* box) const {
  const Mat3 R = pose.q.toRotationMatrix();
  out.n_vertices_ = n_vertices_;
  out.n_faces_ = n_faces_;
  if (box) {
    Aabb b;  // aabb(): expand in vertex order
    for (int i = 0; i < n_vertices_; ++i) {
      out.vertices_[i] = pose.x + rotated(R, vertices_[i]);
      b.expand(out.vertices_[i]);
    }
    *box = b;
  } else {
    for (int i = 0; i < n_vertices_; ++i) out.vertices_[i] = pose.x + rotated(R, vertices_[i]);
  }
  for (int f = 0; f < n_faces_; ++f) {
    out.normals_[f] = rotated(R, normals_[f]);
    out.offsets_[f] = offsets_[f] + out.normals_[f].dot(pose.x);
  }
  share_topology(out);
}

void ConvexPolyhedron::rotate_into(const Quat& q, Vec3* rot) const {
  const Mat3 R = q.toRotationMatrix();
  for (int i = 0; i < n_vertices_; ++i) rot[i] = rotated(R, vertices_[i]);
  for (int f = 0; f < n_faces_; ++f) rot[n_vertices_ + f] = rotated(R, normals_[f]);
}

void ConvexPolyhedron::place_rotated_into(const Vec3& x, const Vec3* rot, ConvexPolyhedron& out, Aabb* box) const {
  out.n_vertices_ = n_vertices_;
  out.n_faces_ = n_faces_;
  if (box) {
    Aabb b;
    for (int i = 0; i < n_vertices_; ++i) {
      out.vertices_[i] = x + rot[i];
      b.expand(out.vertices_[i]);
    }
    *box = b;
  } else {
    for (int i = 0; i < n_vertices_; ++i) out.vertices_[i] = x + rot[i];
  }
  const Vec3* rn = rot + n_vertices_;
  for (int f = 0; f < n_faces_; ++f) {
    out.normals_[f] = rn[f];
    out.offsets_[f] = offsets_[f] + out.normals_[f].dot(x);
  }
  share_topology(out);
}

ConvexPolyhedron ConvexPolyhedron::transformed(const Pose& pose) const {
  ConvexPolyhedron out;
  transform_into(pose, out);
  return out;
}

void ConvexPolyhedron::translate(const Vec3& t) {
  for (int i = 0; i < n_vertices_; ++i) vertices_[i] += t;
  for (int f = 0; f < n_faces_; ++f) offsets_[f] += normals_[f].dot(t);
}

Aabb ConvexPolyhedron::aabb() const {
  Aabb b;
  for (int i = 0; i < n_vertices_; ++i) b.expand(vertices_[i]);
  return b;
}

BoundingSphere ConvexPolyhedron::bounding_sphere(const Vec3& center) const {
  double r2 = 0.0;
  for (int i = 0; i < n_vertices_; ++i) r2 = std::max(r2, (vertices_[i] - center).squaredNorm());
  return {center, std::sqrt(r2)};
}

double ConvexPolyhedron::diameter() const {
  double d2 = 0.0;
  for (int i = 0; i < n_vertices_; ++i)
    for (int j = i + 1; j < n_vertices_; ++j) d2 = std::max(d2, (vertices_[i] - vertices_[j]).squaredNorm());
  return std::sqrt(d2);
}

Vec3 ConvexPolyhedron::vertex_mean() const {
  Vec3 c = Vec3::Zero();
  for (int i = 0; i < n_vertices_; ++i) c += vertices_[i];
  return n_vertices_ ? Vec3(c / n_vertices_) : c;
}

bool ConvexPolyhedron::contains(const Vec3& p, double tol) const {
  for (int f = 0; f < n_faces_; ++f)
    if (plane_distance(f, p) > tol) return false;
  return true;
}

}  // namespace ridgedem::geometry
