// ridgedem/geometry/convex_polyhedron.hpp — a convex polyhedron with a fixed small capacity.
//
// Vertices, faces as vertex loops (counter-clockwise seen from outside) and outward plane equations
// n·x = d with |n| = 1. Storage is inline (no heap), so copying, posing and clipping in the per-step paths
// allocate nothing. Capacity: kMaxVertices vertices, kMaxFaces faces, kMaxFaceIndices face-vertex entries
// (= twice the number of edges); this covers 3D Voronoi cells (≤ ~40 vertices, ~22 faces) and the prisms of
// a 2D Voronoi floe (≤ ~15 sides).
//
// Construction (from_faces, box, prism) may allocate and validates: planarity within a tolerance relative to
// the body size, convexity, closedness and positive volume; failures throw GeometryError naming the defect.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace ridgedem::geometry {

struct Aabb {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void expand(const Vec3& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  bool overlaps(const Aabb& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
};

struct BoundingSphere {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
};

/// The polyhedron's surface as a graph of simple (degree-3) vertices: the form the contact clipper works on
/// (geometry/overlap.cpp). A vertex where d > 3 faces meet is split into a chain of d − 2 coincident graph
/// vertices joined by zero-length edges, so every polyhedron has exactly 2F − 4 graph vertices (Euler:
/// Σ (d_v − 2) = 2E − 2V = 2F − 4). For graph vertex i, nbr[i] lists its three neighbours counter-clockwise seen
/// from outside and face[i][j] is the face between nbr[i][j] and nbr[i][(j+1)%3]; walking a face
/// counter-clockwise, one arrives at i from nbr[i][s] and leaves towards nbr[i][(s+2)%3] along face[i][(s+2)%3].
/// rev[i][j] is the slot of i in nbr[nbr[i][j]] (so walks need no search); vertex[i] is the polyhedron vertex
/// that graph vertex i sits at. Fixed by the topology: posing keeps it.
struct VertexGraph {
  static constexpr int kMax = 60;  ///< 2 kMaxFaces − 4 (checked below)
  std::int32_t n = 0;
  std::array<std::array<std::uint8_t, 3>, kMax> nbr{};
  std::array<std::array<std::uint8_t, 3>, kMax> face{};
  std::array<std::array<std::uint8_t, 3>, kMax> rev{};
  std::array<std::uint8_t, kMax> vertex{};
};

class ConvexPolyhedron {
 public:
  static constexpr int kMaxVertices = 48;
  static constexpr int kMaxFaces = 32;
  static constexpr int kMaxFaceIndices = 160;

  ConvexPolyhedron() = default;

  /// Builds from vertex coordinates and faces (vertex index loops, counter-clockwise from outside).
  /// `name` is used in error messages. Throws GeometryError if capacity is exceeded, a face has fewer than
  /// three vertices, the normals are inconsistent (not convex) or the volume is not positive.
  static ConvexPolyhedron from_faces(std::span<const Vec3> vertices, const std::vector<std::vector<int>>& faces,
                                     const std::string& name = "polyhedron");
  /// Axis-aligned box centred at the origin with the given half extents [m].
  static ConvexPolyhedron box(const Vec3& half_extents);
  /// Right prism: the polygon (counter-clockwise in the xy plane) extruded from z0 to z1 > z0.
  static ConvexPolyhedron prism(std::span<const Vec2> polygon_ccw, double z0, double z1);

  int num_vertices() const { return n_vertices_; }
  int num_faces() const { return n_faces_; }
  const Vec3& vertex(int i) const { return vertices_[i]; }
  const Vec3& normal(int f) const { return normals_[f]; }
  double offset(int f) const { return offsets_[f]; }
  int face_size(int f) const { return face_begin_[f + 1] - face_begin_[f]; }
  int face_vertex(int f, int k) const { return face_index_[face_begin_[f] + k]; }
  /// The surface as a graph of degree-3 vertices (see VertexGraph).
  const VertexGraph& graph() const { return graph_; }

  /// Returns this polyhedron moved by the rigid pose (world = x + R(q) body). Allocation-free.
  ConvexPolyhedron transformed(const Pose& pose) const;
  /// In-place variant writing into `out` (which may alias nothing else); with `box`, also out.aabb() into it, from
  /// the same pass over the vertices. Allocation-free.
  void transform_into(const Pose& pose, ConvexPolyhedron& out, Aabb* box = nullptr) const;
  /// Entries rotate_into writes: one per vertex, then one per face.
  int num_rotated() const { return n_vertices_ + n_faces_; }
  /// The vertices and face normals rotated by q and not translated, R(q) v and R(q) n, as transform_into computes
  /// them, into rot[0, num_rotated()).
  void rotate_into(const Quat& q, Vec3* rot) const;
  /// transform_into(Pose{x, q}, out, box) from rotate_into(q)'s output `rot`: the same bits without the
  /// rotations (a body that only translates is re-posed by additions). Allocation-free.
  void place_rotated_into(const Vec3& x, const Vec3* rot, ConvexPolyhedron& out, Aabb* box = nullptr) const;
  /// Translates in place.
  void translate(const Vec3& t);

  Aabb aabb() const;
  /// Sphere about `center` enclosing every vertex.
  BoundingSphere bounding_sphere(const Vec3& center) const;
  /// Largest distance between any two vertices (a size scale for relative tolerances).
  double diameter() const;
  /// Mean of the vertices (a robust interior point).
  Vec3 vertex_mean() const;

  /// Signed distance of p to the plane of face f (positive outside).
  double plane_distance(int f, const Vec3& p) const { return normals_[f].dot(p) - offsets_[f]; }
  /// True if p lies inside or within tol of the boundary.
  bool contains(const Vec3& p, double tol = 0.0) const;

  /// Recomputes plane equations from the vertex loops (Newell normals, offsets through the face centroid).
  void recompute_planes();

 private:
  std::int32_t n_vertices_ = 0;
  std::int32_t n_faces_ = 0;
  std::array<Vec3, kMaxVertices> vertices_;
  std::array<Vec3, kMaxFaces> normals_;
  std::array<double, kMaxFaces> offsets_{};
  std::array<std::uint16_t, kMaxFaces + 1> face_begin_{};
  std::array<std::uint8_t, kMaxFaceIndices> face_index_{};
  VertexGraph graph_;
  /// Identifies the topology (face loops and graph): set by from_faces, shared by copies and posed copies, so
  /// transform_into copies the topology (about 0.8 kB) only into a polyhedron that does not have it yet — the
  /// per-step re-posing of a particle then writes vertices and planes only. 0 = none.
  std::uint64_t topology_id_ = 0;

  void build_graph(const std::string& name);
  /// Gives `out` this topology unless it has it already (see topology_id_).
  void share_topology(ConvexPolyhedron& out) const;
};
static_assert(VertexGraph::kMax == 2 * ConvexPolyhedron::kMaxFaces - 4, "a polyhedron has 2F - 4 graph vertices");

}  // namespace ridgedem::geometry
