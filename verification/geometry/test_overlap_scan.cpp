// Rung `geometry` — the overlap integration's face walks (lib/geometry/overlap.cpp, step 6) against the scan they
// replace, bit for bit.
//
// Claim: integrate() walks each face of the intersection from the first corner of its plane label, in corner
// order, and checks that these walks start at their smallest corners, close, and cover every corner once; only
// otherwise does it scan all corners for faces not yet walked. Both must sum the same faces in the same order, so
// the results must be identical to the bit. This file compiles overlap.cpp itself with the scan forced
// (RIDGEDEM_OVERLAP_FORCE_SCAN) and its entry points renamed (overlap_scan), and compares with the library's
// overlap() on every contact type of the overlap rung: rotated rubble (simple and higher-degree vertices),
// floe prisms sharing top and bottom planes, identical bodies, containment, touching and separated pairs, each
// with and without the temporal-coherence hint over a sequence of small motions.
// Tolerance: none (bitwise equality of V, the centroid, S and the moments, the return value and the hint). A walk
// started at a wrong corner, a face walked twice or missed, or a different face order changes the round-off of
// V (~1e-16 relative) and fails.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "geometry/convex_polyhedron.hpp"
#include "geometry/exact_shift.hpp"
#include "random_polyhedra.hpp"

// Everything overlap.cpp includes is parsed above, so the renaming touches only overlap.hpp and overlap.cpp.
#define RIDGEDEM_OVERLAP_FORCE_SCAN 1
#define overlap overlap_scan
#include "../../lib/geometry/overlap.cpp"
#undef overlap

namespace ridgedem::geometry {
bool overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, Overlap& out, OverlapHint* hint);
}

using namespace ridgedem;
using namespace ridgedem::geometry;

namespace {

struct Tally {
  int calls = 0, hits = 0;
};

// Both versions on (a, b), each with its own hint (or none); requires the same bits.
void same_bits(const ConvexPolyhedron& a, const ConvexPolyhedron& b, OverlapHint* h_lib, OverlapHint* h_scan,
               Tally& t) {
  Overlap o_lib, o_scan;
  const bool r_lib = overlap(a, b, o_lib, h_lib);
  const bool r_scan = overlap_scan(a, b, o_scan, h_scan);
  ++t.calls;
  t.hits += r_lib;
  REQUIRE(r_lib == r_scan);
  REQUIRE(std::memcmp(&o_lib, &o_scan, sizeof o_lib) == 0);
  if (h_lib) {
    REQUIRE(h_lib->separating_face == h_scan->separating_face);
    REQUIRE(h_lib->first_cut == h_scan->first_cut);
  }
}

// A sequence of small motions of b (rotation about its vertex mean, translation towards a), as in a contact's
// life, compared with and without hints at every step.
void sequence(Rng& rng, const ConvexPolyhedron& a, ConvexPolyhedron b, double size, int steps, Tally& t) {
  OverlapHint h_lib, h_scan;
  const Vec3 dir = (a.vertex_mean() - b.vertex_mean()).normalized();
  for (int s = 0; s < steps; ++s) {
    same_bits(a, b, &h_lib, &h_scan, t);
    same_bits(a, b, nullptr, nullptr, t);
    same_bits(b, a, nullptr, nullptr, t);
    const Vec3 axis = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    b = testing::rotated_about(b, b.vertex_mean(), axis, rng.uniform(0.0, 2e-3));
    b.translate(dir * (size * rng.uniform(-2e-4, 1e-3)));
  }
}

}  // namespace

TEST_CASE("integration from the faces' first corners equals the corner scan bit for bit", "[geometry][overlap]") {
  Rng rng(21);
  Tally t;
  const Vec3 axes(0.5, 0.35, 0.25);
  SECTION("rubble: every contact type, hints over small motions") {
    for (int k = 0; k < 300; ++k) {
      const auto a = testing::random_rubble(rng, 6 + k % 13, axes), b = testing::random_rubble(rng, 12, axes);
      const Vec3 x0(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-1, 1));
      const Vec3 dir = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
      sequence(rng, a.transformed(Pose{x0, testing::random_rotation(rng)}),
               b.transformed(Pose{x0 + rng.uniform(0.0, 0.9) * dir, testing::random_rotation(rng)}), 1.0, 4, t);
    }
    REQUIRE(t.hits > t.calls / 4);  // most pairs overlap, so the integration is what is compared
  }
  SECTION("floe prisms with coplanar tops and bottoms, frusta, identical and contained bodies") {
    for (int k = 0; k < 100; ++k) {
      const auto poly = testing::floe_polygon(rng, 1.0, 0.1);
      const Pose P{Vec3(rng.uniform(-50, 50), rng.uniform(-5, 5), 0.0), testing::random_rotation(rng)};
      const auto pa = ConvexPolyhedron::prism(poly, -0.93, 0.07).transformed(P);
      const auto pb = testing::translated(ConvexPolyhedron::prism(testing::mirror_polygon(poly), -0.93, 0.07),
                                          Vec3(-1e-4 * (k % 5), 0, 0))
                          .transformed(P);
      sequence(rng, pa, pb, 2.0, 3, t);
      const auto fa = testing::hex_frustum(1.0, 0.8, -0.5, 0.5).transformed(P);
      const auto fb = testing::translated(testing::hex_frustum(1.0, 0.8, -0.5, 0.5), Vec3(1.5, 0.2, 0)).transformed(P);
      sequence(rng, fa, fb, 2.0, 3, t);
      same_bits(pa, pa, nullptr, nullptr, t);
      const auto inner = testing::random_rubble(rng, 12, axes).transformed(Pose{P.x, testing::random_rotation(rng)});
      const auto outer = ConvexPolyhedron::box(Vec3(1, 1, 1)).transformed(P);
      same_bits(inner, outer, nullptr, nullptr, t);
      same_bits(outer, inner, nullptr, nullptr, t);
    }
    REQUIRE(t.hits > t.calls / 2);
  }
}
