// Rung `geometry` — the simple-vertex surface graph of a convex polyhedron (VertexGraph, convex_polyhedron.hpp),
// the representation the contact clipper (geometry/overlap.cpp) cuts in place.
//
// Claims and references:
//  1. Count: every closed genus-0 polyhedron has exactly 2F − 4 graph vertices (Euler: Σ_v (d_v − 2) =
//     2E − 2V = 2F − 4), whether its vertices are simple (boxes, prisms, Voronoi cells: graph = polyhedron) or
//     not (triangulated rubble hulls, pyramids and the octahedron, whose vertices of degree d > 3 become chains
//     of d − 2).
//  2. Consistency: the adjacency is symmetric (nbr[nbr[i][j]][rev[i][j]] == i), and the two corners of every
//     edge carry the two faces that meet there (face[i][j] and face[i][j−1] on one side are face[k][r−1] and
//     face[k][r] on the other, r = rev[i][j]).
//  3. Faces: walking every corner by the VertexGraph rule (arrive through slot s, leave through (s+2) mod 3)
//     traces each face's counter-clockwise vertex loop exactly once — the same cyclic sequence of polyhedron
//     vertices as the face list, once consecutive copies of a split vertex are merged — so the clipper's
//     integration sees the faces the polyhedron has.
//  4. Posing keeps the graph (topology only); posing into a polyhedron of another topology replaces it (the
//     re-posing copies topology only when it differs).
// All checks are exact (integer topology); a wrong slot or face label fails them outright.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <vector>

#include "geometry/convex_polyhedron.hpp"
#include "random_polyhedra.hpp"

using namespace ridgedem;
using namespace ridgedem::geometry;

namespace {

// Cyclic sequences equal up to rotation.
bool same_cycle(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size()) return false;
  const std::size_t n = a.size();
  for (std::size_t s = 0; s < n; ++s) {
    bool ok = true;
    for (std::size_t k = 0; k < n && ok; ++k) ok = a[k] == b[(k + s) % n];
    if (ok) return true;
  }
  return false;
}

void check_graph(const ConvexPolyhedron& p) {
  const VertexGraph& g = p.graph();
  REQUIRE(g.n == 2 * p.num_faces() - 4);
  for (int i = 0; i < g.n; ++i) {
    REQUIRE(g.vertex[i] < p.num_vertices());
    for (int j = 0; j < 3; ++j) {
      const int k = g.nbr[i][j], r = g.rev[i][j];
      REQUIRE(k < g.n);
      REQUIRE(k != i);
      REQUIRE(static_cast<int>(g.nbr[k][r]) == i);
      // The edge i–k separates face[i][j] (ahead of it around i) and face[i][j−1]; seen from k, the same two.
      REQUIRE(g.face[i][j] == g.face[k][(r + 2) % 3]);
      REQUIRE(g.face[i][(j + 2) % 3] == g.face[k][r]);
    }
  }
  // Walk every corner once.
  std::vector<std::array<bool, 3>> seen(g.n, {false, false, false});
  std::vector<int> found(p.num_faces(), 0);
  for (int v0 = 0; v0 < g.n; ++v0)
    for (int j0 = 0; j0 < 3; ++j0) {
      if (seen[v0][j0]) continue;
      const int f = g.face[v0][j0];
      std::vector<int> loop{g.vertex[v0]};
      seen[v0][j0] = true;
      int cur = g.nbr[v0][j0], sl = g.rev[v0][j0];
      for (int guard = 0; guard <= g.n; ++guard) {
        const int c = (sl + 2) % 3;
        REQUIRE_FALSE(seen[cur][c]);
        seen[cur][c] = true;
        REQUIRE(static_cast<int>(g.face[cur][c]) == f);
        if (loop.back() != g.vertex[cur]) loop.push_back(g.vertex[cur]);  // merge a split vertex's copies
        const int nxt = g.nbr[cur][c];
        if (nxt == v0) break;
        sl = g.rev[cur][c];
        cur = nxt;
      }
      if (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
      std::vector<int> want;
      for (int k = 0; k < p.face_size(f); ++k) want.push_back(p.face_vertex(f, k));
      INFO("face " << f);
      REQUIRE(same_cycle(loop, want));
      ++found[f];
    }
  for (int f = 0; f < p.num_faces(); ++f) REQUIRE(found[f] == 1);
}

}  // namespace

TEST_CASE("simple-vertex graphs of simple and non-simple polyhedra", "[geometry][graph]") {
  SECTION("box and prisms: simple vertices, graph = polyhedron") {
    const auto box = ConvexPolyhedron::box(Vec3(0.5, 0.3, 0.2));
    check_graph(box);
    REQUIRE(box.graph().n == box.num_vertices());
    Rng rng(3);
    for (int k = 0; k < 20; ++k) {
      const auto prism = ConvexPolyhedron::prism(testing::floe_polygon(rng, 1.0, 0.1), -0.93, 0.07);
      check_graph(prism);
      REQUIRE(prism.graph().n == prism.num_vertices());
    }
  }
  SECTION("octahedron and pyramid: degree-4 vertices become chains") {
    const std::vector<Vec3> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const std::vector<std::vector<int>> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                             {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    const auto oct = ConvexPolyhedron::from_faces(v, f, "octahedron");
    check_graph(oct);
    REQUIRE(oct.graph().n == 12);  // 6 vertices of degree 4 → 2 each
    const std::vector<Vec3> pv = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1}};
    const std::vector<std::vector<int>> pf = {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    const auto pyr = ConvexPolyhedron::from_faces(pv, pf, "pyramid");
    check_graph(pyr);
    REQUIRE(pyr.graph().n == 6);  // apex of degree 4 → 2, four base vertices of degree 3
  }
  SECTION("re-posing into a polyhedron of another topology replaces the topology") {
    // transform_into copies the face loops and the graph only when the target's topology differs (the
    // per-step re-posing of a particle skips them): posing a box into a former prism must yield the box.
    Rng rng(4);
    const auto box = ConvexPolyhedron::box(Vec3(0.5, 0.3, 0.2));
    const auto prism = ConvexPolyhedron::prism(testing::floe_polygon(rng, 1.0, 0.1), -0.93, 0.07);
    ConvexPolyhedron out;
    prism.transform_into(Pose{Vec3(1, 0, 0), Quat::Identity()}, out);
    REQUIRE(out.num_faces() == prism.num_faces());
    box.transform_into(Pose{Vec3(0, 2, 0), testing::random_rotation(rng)}, out);
    REQUIRE(out.num_faces() == 6);
    REQUIRE(out.graph().n == 8);
    for (int f = 0; f < 6; ++f)
      for (int k = 0; k < 4; ++k) REQUIRE(out.face_vertex(f, k) == box.face_vertex(f, k));
    check_graph(out);
    box.transform_into(Pose{Vec3(0, 0, 3), testing::random_rotation(rng)}, out);  // same topology again
    check_graph(out);
    for (int i = 0; i < 8; ++i) REQUIRE(out.graph().nbr[i] == box.graph().nbr[i]);
  }
  SECTION("rubble hulls (vertices of degree up to ~7), posed") {
    Rng rng(8);
    for (int k = 0; k < 40; ++k) {
      const auto r = testing::random_rubble(rng, 6 + k % 13, Vec3(0.5, 0.35, 0.25));
      check_graph(r);
      const auto posed = r.transformed(Pose{Vec3(1, 2, 3), testing::random_rotation(rng)});
      REQUIRE(posed.graph().n == r.graph().n);
      for (int i = 0; i < r.graph().n; ++i) {
        REQUIRE(posed.graph().nbr[i] == r.graph().nbr[i]);
        REQUIRE(posed.graph().face[i] == r.graph().face[i]);
      }
    }
  }
}
